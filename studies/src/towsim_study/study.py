"""A study file (TOML), read and checked whole before anything runs.

Every problem found is reported at once, each naming its key and value."""

import csv
import difflib
import itertools
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from . import maneuvers
from .distributions import DistributionError, parse_distribution, read_report, report_distribution
from .interface import Interface
from .system_file import BaseSystem, SystemFileError
from .units import SUFFIXES, UnitError, to_si

MAX_STUDY_BYTES = 1_000_000
MAX_SAMPLES = 1_000_000
MAX_RUNS = 10_000_000
MAX_STEPS = 1_000_000
MAX_TABLE_ROWS = 1_000_000
MAX_ZIGZAG_LEGS = 10_000
MODES = ("fast", "accurate", "dynamic")
TOP_LEVEL = ("mode", "samples", "seed", "system", "step", "output_interval", "maneuver", "conditions",
             "uncertain", "parameters")
# Maneuver keys: name -> (quantity, default; None = required).
COMMON_KEYS = {"speed": ("speed", None), "cable_payed_out": ("length", None), "duration": ("time", None),
               "heading": ("angle", 0.0)}
KIND_KEYS = {
    "straight": {},
    "turn": {"turn_rate": ("angular rate", None), "start": ("time", 0.0)},
    "zigzag": {"turn_rate": ("angular rate", None), "start": ("time", 0.0),
               "heading_change": ("angle", math.radians(20.0)), "length": ("length", 0.0)},
    "williamson": {"turn_rate": ("angular rate", None), "start": ("time", 0.0)},
    "csv": {"path": (None, None)},
}
CONDITION_KEYS = {"speed": "speed", "cable_payed_out": "length", "turn_rate": "angular rate"}
MAX_CONDITION_VALUES = 1000
# FMU variables a study may sample or fix besides Real parameters: inputs held for the whole run
# (the winch's demands with `winch.mode` fixed in [parameters]: a study of the depth held).
HELD_INPUTS = ("current.direction", "current.speedDifference", "winch.depthDemand", "winch.tensionDemand",
               "winch.rate")
# Set by the study itself, not by [uncertain] or [parameters].
OWNED = {"mode": "the study's top-level `mode`", "systemFile": "the study's top-level `system`",
         "turnRateSource": "the maneuver", "ship.speed": "the maneuver / [conditions]",
         "ship.heading": "the maneuver", "ship.yawRate": "the maneuver",
         "cablePayedOut": "the maneuver / [conditions]"}
# What fast mode's metamodel is fitted for: changing these needs another metamodel.
FITTED_FOR = ("ship.length", "waterTemperature")
TABLE_COLUMNS = ("ship.speed", "ship.heading", "ship.yawRate", "cablePayedOut")


class StudyError(ValueError):
    """Everything wrong with a study file, one problem a line."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(self.problems))


@dataclass(frozen=True)
class Uncertain:
    name: str
    target: str  # "system" (a system-file key) or "fmu" (an FMU variable)
    distribution: object
    unit: str  # the SI unit of the values, "" for a number


@dataclass(frozen=True)
class Condition:
    speed: float | None  # m/s; None: from the maneuver's table
    cable_payed_out: float | None  # m; None: from the maneuver's table
    turn_rate: float | None  # rad/s; None for maneuvers without one

    def label(self) -> str:
        parts = []
        if self.speed is not None:
            parts.append(f"{self.speed / SUFFIXES['speed']['kn']:.4g} kn")
        if self.cable_payed_out is not None:
            parts.append(f"{self.cable_payed_out / SUFFIXES['length']['ft']:.4g} ft")
        if self.turn_rate is not None:
            parts.append(f"{math.degrees(self.turn_rate):.4g} deg/s")
        return ", ".join(parts) or "as recorded"


@dataclass(frozen=True)
class Study:
    path: str
    mode: str
    samples: int
    seed: int
    step: float  # s
    output_interval: float  # s
    system: BaseSystem | None  # None: the FMU's built-in default system ("")
    maneuver: dict  # kind and SI values; speed / cable / turn rate come from each condition
    conditions: tuple
    uncertain: tuple
    parameters: dict  # FMU variable name -> value set at every run (SI, codes, booleans, text)
    notes: tuple = ()  # what the study leaves out, said before it runs

    @property
    def steps(self) -> int:
        return round(self.maneuver["duration"] / self.step)

    def maneuver_at(self, condition: Condition) -> maneuvers.Maneuver:
        m = self.maneuver
        speed, cable = condition.speed, condition.cable_payed_out
        common = dict(kind=m["kind"], duration=m["duration"], speed=speed, cable_payed_out=cable, heading=m["heading"])
        if m["kind"] == "csv":
            return maneuvers.Maneuver(table_times=m["table_times"], table=m["table"], **common)
        values = dict(m, speed=speed, cable_payed_out=cable, turn_rate=condition.turn_rate)
        return maneuvers.Maneuver(segments=maneuvers.SEGMENTS[m["kind"]](**values), **common)


def load(path, interface: Interface) -> Study:
    """The study in `path`, checked against the FMU's `interface`; raises StudyError."""
    path = Path(path)
    problems = []
    try:
        with open(path, "rb") as file:
            data = file.read(MAX_STUDY_BYTES + 1)
        if len(data) > MAX_STUDY_BYTES:
            raise StudyError([f"{path}: larger than {MAX_STUDY_BYTES} bytes"])
        raw = tomllib.loads(data.decode("utf-8"))
    except OSError as error:
        raise StudyError([f"{path}: {error.strerror}"]) from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
        raise StudyError([f"{path}: not a TOML file: {error}"]) from None
    here = path.parent

    for key in raw:
        if key not in TOP_LEVEL:
            problems.append(f"{key}: unknown key{suggest(key, TOP_LEVEL)} (allowed: {', '.join(TOP_LEVEL)})")
    mode = raw.get("mode", "fast")
    if mode not in MODES:
        problems.append(f"mode = {mode!r}: allowed: {', '.join(MODES)}")
    samples = integer(raw, "samples", 1, MAX_SAMPLES, problems, required=True)
    seed = integer(raw, "seed", 0, 2**63 - 1, problems, required=True)
    step = quantity(raw, "step", "time", 0.2, problems, positive=True)
    output_interval = quantity(raw, "output_interval", "time", 1.0, problems, positive=True)
    if step and output_interval and not is_multiple(output_interval, step):
        problems.append(f"output_interval = {raw.get('output_interval', 1.0)!r}: must be a whole number of steps "
                        f"(step = {step!r} s)")

    system = None
    if "system" in raw:
        if isinstance(raw["system"], str):
            try:
                system = BaseSystem.from_file(here / raw["system"])
            except SystemFileError as error:
                problems.append(f"system = {raw['system']!r}: {error}")
        else:
            problems.append(f"system = {raw['system']!r}: expected the path of a system file")

    maneuver = read_maneuver(raw.get("maneuver"), here, problems)
    conditions = read_conditions(raw.get("conditions", {}), maneuver, problems)
    if step and maneuver.get("duration"):
        if maneuver["duration"] / step > MAX_STEPS:
            problems.append(f"maneuver.duration: {maneuver['duration']!r} s is more than {MAX_STEPS} steps of {step!r} s")
        elif not is_multiple(maneuver["duration"], step):
            problems.append(f"maneuver.duration: {maneuver['duration']!r} s is not a whole number of steps "
                            f"(step = {step!r} s)")

    parameters = read_parameters(raw.get("parameters", {}), interface, here, problems)
    base = system if system is not None else BaseSystem.default()
    notes = []
    uncertain = read_uncertain(raw.get("uncertain", {}), interface, base, here, problems, notes)
    if mode == "fast":
        refit = [u.name for u in uncertain if u.target == "system" or u.name in FITTED_FOR]
        if refit:
            problems.append(f"uncertain: {', '.join(refit)}: fast mode's metamodel is fitted for one system "
                            "(system file, ship.length, waterTemperature); sample these in accurate or dynamic mode")
    if samples and conditions and len(conditions) * (samples + 1) > MAX_RUNS:
        problems.append(f"samples = {samples}: {len(conditions)} conditions x (samples + the nominal run) is "
                        f"more than {MAX_RUNS} runs")
    if any(u.name.startswith("current.") for u in uncertain) and "currentCorrection" not in parameters:
        parameters["currentCorrection"] = True
    if problems:
        raise StudyError(problems)
    if system is None and any(u.target == "system" for u in uncertain):
        system = base
    return Study(str(path), mode, samples, seed, step, output_interval, system, maneuver, tuple(conditions),
                 tuple(uncertain), parameters, tuple(notes))


def read_maneuver(table, here: Path, problems) -> dict:
    if not isinstance(table, dict):
        problems.append("maneuver: missing table [maneuver] (kind = straight, turn, zigzag, williamson or csv)")
        return {}
    kind = table.get("kind")
    if kind not in KIND_KEYS:
        problems.append(f"maneuver.kind = {kind!r}: allowed: {', '.join(KIND_KEYS)}")
        return {}
    keys = dict(COMMON_KEYS, **KIND_KEYS[kind])
    out = {"kind": kind}
    for key in table:
        if key != "kind" and key not in keys:
            problems.append(f"maneuver.{key}: unknown key for kind {kind}{suggest(key, keys)} "
                            f"(allowed: {', '.join(keys)})")
    if kind == "csv":
        given = table.get("path")
        if not isinstance(given, str):
            problems.append(f"maneuver.path = {given!r}: expected the path of a CSV table")
            return out
        try:
            out["table_times"], out["table"] = read_table(here / given)
        except ValueError as error:
            problems.append(f"maneuver.path: {error}")
            return out
        keys["duration"] = ("time", out["table_times"][-1] - out["table_times"][0])
        for column, key in (("ship.speed", "speed"), ("cablePayedOut", "cable_payed_out")):
            if column in out["table"]:
                if key in table:
                    problems.append(f"maneuver.{key}: the table gives {column} already")
                del keys[key]
                out[key] = None  # from the table
        del keys["path"]
    for key, (kind_of_value, default) in keys.items():
        where = f"maneuver.{key}"
        if key not in table:
            if default is None:
                problems.append(f"{where}: missing (a {kind_of_value}, e.g. {example(kind_of_value)})")
            out[key] = default
            continue
        try:
            out[key] = to_si(table[key], kind_of_value)
        except UnitError as error:
            problems.append(f"{where} = {table[key]!r}: {error}")
            out[key] = default
    if out.get("duration") is not None and not 0.0 < out["duration"]:
        problems.append(f"maneuver.duration = {table.get('duration')!r}: must be > 0 s")
    for key in ("speed", "cable_payed_out", "start", "length", "heading_change"):
        if out.get(key) is not None and out[key] < 0.0:
            problems.append(f"maneuver.{key} = {table.get(key)!r}: must be >= 0")
    if kind in ("zigzag", "williamson") and out.get("turn_rate") == 0.0:
        problems.append(f"maneuver.turn_rate = {table.get('turn_rate')!r}: a {kind} needs a turn rate other than 0")
    if kind == "zigzag" and out.get("heading_change") == 0.0:
        problems.append(f"maneuver.heading_change = {table.get('heading_change')!r}: must be > 0")
    elif kind == "zigzag" and all(out.get(k) for k in ("turn_rate", "heading_change", "duration")):
        leg = out["heading_change"] / abs(out["turn_rate"]) + (out["length"] / out["speed"] if out["speed"] else 0.0)
        if (out["duration"] - out["start"]) / leg > MAX_ZIGZAG_LEGS:
            problems.append(f"maneuver.heading_change = {table.get('heading_change')!r}: more than {MAX_ZIGZAG_LEGS} "
                            f"zigzag legs in {out['duration']!r} s at turn_rate = {table.get('turn_rate')!r}")
    return out


def read_table(path: Path):
    """A recorded maneuver: `time [s]` and any of the FMU's ship inputs, `NAME [unit]` columns."""
    try:
        file = open(path, newline="", encoding="utf-8")
    except OSError as error:
        raise ValueError(f"{path}: {error.strerror}") from None
    with file:
        reader = csv.reader(file)
        header = next(reader, None)
        if not header:
            raise ValueError(f"{path}: empty")
        columns = []
        for index, cell in enumerate(header, start=1):
            name, _, unit = cell.strip().partition("[")
            name, unit = name.strip(), unit.rstrip("] ").strip()
            if name != "time" and name not in TABLE_COLUMNS:
                raise ValueError(f"{path} line 1 column {index}: '{cell}' is not one of time, "
                                 f"{', '.join(TABLE_COLUMNS)}")
            quantity_of = {"time": "time", "ship.speed": "speed", "ship.heading": "angle",
                           "ship.yawRate": "angular rate", "cablePayedOut": "length"}[name]
            if unit not in SUFFIXES[quantity_of]:
                raise ValueError(f"{path} line 1 column {index}: unit '{unit}' of {name} is not one of "
                                 f"{', '.join(u for u in SUFFIXES[quantity_of] if u)}")
            columns.append((name, quantity_of, unit))
        names = [c[0] for c in columns]
        if "time" not in names or len(set(names)) != len(names):
            raise ValueError(f"{path} line 1: needs one `time [s]` column and each input once")
        if "ship.heading" not in names and "ship.yawRate" not in names:
            raise ValueError(f"{path} line 1: needs ship.heading or ship.yawRate")
        values = {name: [] for name in names}
        for line, row in enumerate(reader, start=2):
            if line > MAX_TABLE_ROWS + 1:
                raise ValueError(f"{path}: more than {MAX_TABLE_ROWS} rows")
            if len(row) != len(columns):
                raise ValueError(f"{path} line {line}: {len(row)} cells, the header has {len(columns)}")
            for index, (cell, (name, quantity_of, unit)) in enumerate(zip(row, columns), start=1):
                try:
                    number = float(cell)
                except ValueError:
                    number = math.nan
                if not math.isfinite(number):
                    raise ValueError(f"{path} line {line} column {index} ({name}): '{cell}' is not a finite number")
                values[name].append(to_si(f"{number!r}{unit}", quantity_of))
    times = values.pop("time")
    if len(times) < 2:
        raise ValueError(f"{path}: needs at least two rows")
    # Two rows at one time are a jump: the later row holds from that time on.
    for line, (earlier, later) in enumerate(zip(times, times[1:]), start=3):
        if later < earlier:
            raise ValueError(f"{path} line {line}: time {later!r} s is before the row above ({earlier!r} s)")
    if times[-1] == times[0]:
        raise ValueError(f"{path}: every row is at {times[0]!r} s")
    if times[0] != 0.0:
        raise ValueError(f"{path} line 2: the table starts at {times[0]!r} s, not 0 s")
    return tuple(times), {name: tuple(column) for name, column in values.items()}


def read_conditions(table, maneuver: dict, problems) -> list:
    if not isinstance(table, dict):
        problems.append(f"conditions: expected a table, got {table!r}")
        return []
    lists = {}
    for key in table:
        if key not in CONDITION_KEYS:
            problems.append(f"conditions.{key}: unknown key{suggest(key, CONDITION_KEYS)} "
                            f"(allowed: {', '.join(CONDITION_KEYS)})")
    for key, kind_of_value in CONDITION_KEYS.items():
        if key in table:
            given = table[key]
            if not isinstance(given, list) or not 1 <= len(given) <= MAX_CONDITION_VALUES:
                problems.append(f"conditions.{key} = {given!r}: expected a list of 1 to {MAX_CONDITION_VALUES} values")
                continue
            if key == "turn_rate" and maneuver.get("kind") in ("straight", "csv"):
                problems.append(f"conditions.turn_rate: a {maneuver['kind']} maneuver has no turn rate")
                continue
            try:
                lists[key] = [to_si(value, kind_of_value) for value in given]
            except UnitError as error:
                problems.append(f"conditions.{key}: {error}")
                continue
            if key != "turn_rate" and min(lists[key]) < 0.0:
                problems.append(f"conditions.{key} = {given!r}: must be >= 0")
            if key == "turn_rate" and maneuver.get("kind") in ("zigzag", "williamson") and 0.0 in lists[key]:
                problems.append(f"conditions.turn_rate = {given!r}: a {maneuver['kind']} needs turn rates other than 0")
        elif maneuver.get(key) is not None:
            lists[key] = [maneuver[key]]
        else:
            lists[key] = [None]
    if len(lists) < len(CONDITION_KEYS):
        return []
    return [Condition(s, c, r) for s, c, r in itertools.product(lists["speed"], lists["cable_payed_out"],
                                                                 lists["turn_rate"])]


def read_parameters(table, interface: Interface, here: Path, problems) -> dict:
    if not isinstance(table, dict):
        problems.append(f"parameters: expected a table, got {table!r}")
        return {}
    out = {}
    for name, given in table.items():
        where = f"parameters.{name} = {given!r}"
        variable = interface.variables.get(name)
        reason = not_settable(name, variable, interface)
        if reason:
            problems.append(f"parameters.{name}: {reason}")
            continue
        if variable.type == "Boolean":
            if not isinstance(given, bool):
                problems.append(f"{where}: expected true or false")
                continue
            out[name] = given
        elif variable.type in ("Integer", "Enumeration"):
            if isinstance(given, str) and given in variable.codes:
                out[name] = variable.codes[given]
            elif isinstance(given, int) and not isinstance(given, bool) and (
                    not variable.codes or given in variable.codes.values()):
                out[name] = given
            else:
                allowed = ", ".join(f"{item} ({code})" for item, code in variable.codes.items()) or "an integer"
                problems.append(f"{where}: allowed: {allowed}")
        elif variable.type == "String":
            if not isinstance(given, str):
                problems.append(f"{where}: expected text (a path)")
                continue
            out[name] = str((here / given).resolve()) if given else ""
        else:
            try:
                out[name] = to_si(given, variable.quantity)
            except UnitError as error:
                problems.append(f"{where}: {error}")
    return out


def read_uncertain(table, interface: Interface, base: BaseSystem, here: Path, problems, notes) -> list:
    if not isinstance(table, dict):
        problems.append(f"uncertain: expected a table, got {table!r}")
        return []
    specs = {}
    report = table.get("calibration_report")
    if report is not None:
        if not isinstance(report, str):
            problems.append(f"uncertain.calibration_report = {report!r}: expected the path of a report (JSON)")
        else:
            try:
                for name, (value, unit, (low, high)) in read_report(here / report).items():
                    specs[name] = ("report", (value, unit, low, high), f"uncertain.calibration_report: {name}")
            except DistributionError as error:
                problems.append(f"uncertain.calibration_report: {error}")
    for name, spec in table.items():
        if name != "calibration_report":
            specs[name] = ("table", spec, f'uncertain."{name}"')  # the study file's own entry wins
    out = []
    for name, (source, spec, where) in specs.items():
        variable = interface.variables.get(name)
        if variable is not None or name in OWNED:
            reason = not_settable(name, variable, interface, sampled=True)
            if reason:
                problems.append(f"{where}: {reason}")
                continue
            target, quantity_of, unit = "fmu", variable.quantity, variable.unit
        elif name in base.keys:
            target, quantity_of, unit = "system", None, ""
        elif source == "report" and name.startswith("filter."):
            notes.append(f"{where}: the filter constants are fast mode's metamodel's, not FMU parameters: "
                         "not sampled")
            continue
        else:
            known = sorted(base.keys) + [v for v in interface.variables if not not_settable(v, interface.variables[v],
                                                                                           interface, sampled=True)]
            problems.append(f"{where}: neither a numeric key of {base.shown} nor an FMU parameter"
                            f"{suggest(name, known)}")
            continue
        try:
            if source == "report":
                value, given_unit, low, high = spec
                convert = report_converter(given_unit, quantity_of)
                distribution = report_distribution(convert(value), convert(low), convert(high))
            else:
                distribution = parse_distribution(spec, value_converter(quantity_of), where)
        except (DistributionError, UnitError) as error:
            problems.append(str(error) if str(error).startswith(where) else f"{where}: {error}")
            continue
        out.append(Uncertain(name, target, distribution, unit))
    return sorted(out, key=lambda u: u.name)


def not_settable(name, variable, interface, sampled=False) -> str:
    """Why a study cannot set FMU variable `name` (empty if it can)."""
    if name in OWNED:
        return f"set by {OWNED[name]}"
    if variable is None:
        return f"not a variable of the FMU{suggest(name, interface.variables)}"
    if name in HELD_INPUTS:
        return ""
    if variable.causality != "parameter":
        return f"the FMU's {variable.causality} {name} cannot be set"
    if sampled and variable.type != "Real":
        return f"a {variable.type} parameter: fix it in [parameters] instead of sampling it"
    return ""


def value_converter(quantity_of):
    """SI from a study-file value: a number (SI) or, for an FMU variable, text with a unit."""
    if quantity_of is None:
        def convert(value):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise UnitError(f"{value!r} is not a finite number (system-file values are SI numbers)")
            return float(value)
        return convert
    return lambda value: to_si(value, quantity_of)


def report_converter(unit: str, quantity_of):
    """SI from a report's value in `unit`. A system-file key's value is in the file's SI unit,
    whichever it names ("1/rad", "kg/m"), unless the unit is one of the suffixes (deg, kn, ft)."""
    if quantity_of is None:
        matches = [q for q in ("angle", "speed", "length", "angular rate", "force")
                   if unit in SUFFIXES[q] and unit not in ("", "-")]
        if not matches:
            return lambda value: float(value)
        quantity_of = matches[0]
    return lambda value: to_si(f"{value!r}{unit}" if unit not in ("", "-") else value, quantity_of)


def integer(raw, key, low, high, problems, required=False):
    if key not in raw:
        if required:
            problems.append(f"{key}: missing (an integer from {low} to {high})")
        return None
    value = raw[key]
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        problems.append(f"{key} = {value!r}: expected an integer from {low} to {high}")
        return None
    return value


def quantity(raw, key, kind_of_value, default, problems, positive=False):
    if key not in raw:
        return default
    try:
        value = to_si(raw[key], kind_of_value)
    except UnitError as error:
        problems.append(f"{key} = {raw[key]!r}: {error}")
        return None
    if positive and not value > 0.0:
        problems.append(f"{key} = {raw[key]!r}: must be > 0")
        return None
    return value


def is_multiple(interval: float, step: float) -> bool:
    ratio = interval / step
    return round(ratio) >= 1 and abs(ratio - round(ratio)) < 1e-9


def suggest(name, known) -> str:
    close = difflib.get_close_matches(name, list(known), n=3, cutoff=0.6)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def example(kind_of_value) -> str:
    return {"speed": "'15kn'", "length": "'520ft'", "time": "'600s'", "angular rate": "'1deg/s'",
            "angle": "'20deg'"}.get(kind_of_value, "a number")

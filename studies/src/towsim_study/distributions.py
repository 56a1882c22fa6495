"""What is uncertain in a study and how each sample draws it.

Every (sample, variable) pair has its own random stream, seeded from the study's seed, the
sample number and the variable's name: a sample's values do not depend on how many samples
there are, which worker draws them, in what order, or which other variables are uncertain."""

import json
import math
import zlib
from dataclasses import dataclass

import numpy as np

# The two-sided 95 % quantile of the normal distribution: a report's interval95 is mean +- this sd.
NORMAL_95 = 1.959963984540054
MAX_REPORT_BYTES = 10_000_000
MAX_VALUES = 100_000


class DistributionError(ValueError):
    pass


@dataclass(frozen=True)
class Normal:
    mean: float
    sd: float

    def draw(self, rng):
        return float(rng.normal(self.mean, self.sd))

    @property
    def nominal(self):
        return self.mean

    def describe(self):
        return f"normal(mean {self.mean!r}, sd {self.sd!r})"


@dataclass(frozen=True)
class Uniform:
    low: float
    high: float

    def draw(self, rng):
        return float(rng.uniform(self.low, self.high))

    @property
    def nominal(self):
        return 0.5 * (self.low + self.high)

    def describe(self):
        return f"uniform({self.low!r}, {self.high!r})"


@dataclass(frozen=True)
class Values:
    values: tuple

    def draw(self, rng):
        return self.values[int(rng.integers(len(self.values)))]

    @property
    def nominal(self):
        return self.values[0]

    def describe(self):
        return f"one of {list(self.values)!r}"


def sample_stream(seed: int, sample: int, name: str) -> np.random.Generator:
    """The random stream of variable `name` in sample `sample`."""
    sequence = np.random.SeedSequence(seed, spawn_key=(sample, zlib.crc32(name.encode("utf-8"))))
    return np.random.Generator(np.random.PCG64(sequence))


def parse_distribution(spec, convert, where: str):
    """A distribution from a study file's `{ normal = [mean, sd] }`, `{ uniform = [low, high] }` or
    `{ values = [...] }`; `convert` turns one given value into SI (raises ValueError)."""
    if not isinstance(spec, dict) or len(spec) != 1:
        raise DistributionError(
            f"{where}: expected one of {{ normal = [mean, sd] }}, {{ uniform = [low, high] }}, "
            f"{{ values = [...] }}; got {spec!r}"
        )
    (kind, given), = spec.items()
    if kind not in ("normal", "uniform", "values"):
        raise DistributionError(f"{where}: unknown distribution '{kind}' (allowed: normal, uniform, values)")
    if not isinstance(given, list):
        raise DistributionError(f"{where}.{kind}: expected a list, got {given!r}")
    if kind in ("normal", "uniform") and len(given) != 2:
        raise DistributionError(f"{where}.{kind}: expected 2 numbers, got {len(given)}")
    if kind == "values" and not 1 <= len(given) <= MAX_VALUES:
        raise DistributionError(f"{where}.values: expected 1 to {MAX_VALUES} values, got {len(given)}")
    try:
        numbers = [convert(value) for value in given]
    except ValueError as error:
        raise DistributionError(f"{where}.{kind}: {error}") from None
    if kind == "normal":
        mean, sd = numbers
        if not sd > 0.0:
            raise DistributionError(f"{where}.normal: sd = {given[1]!r} must be > 0")
        return Normal(mean, sd)
    if kind == "uniform":
        low, high = numbers
        if not low < high:
            raise DistributionError(f"{where}.uniform: low = {given[0]!r} must be < high = {given[1]!r}")
        return Uniform(low, high)
    return Values(tuple(numbers))


def read_report(path) -> dict:
    """A calibration report's estimates: name -> (value, unit, (low, high)) as written."""
    try:
        with open(path, "rb") as file:
            data = file.read(MAX_REPORT_BYTES + 1)
    except OSError as error:
        raise DistributionError(f"calibration report {path}: {error.strerror}") from None
    if len(data) > MAX_REPORT_BYTES:
        raise DistributionError(f"calibration report {path}: larger than {MAX_REPORT_BYTES} bytes")
    try:
        report = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise DistributionError(f"calibration report {path}: not JSON: {error}") from None
    estimates = report.get("estimates") if isinstance(report, dict) else None
    if not isinstance(estimates, dict) or not estimates:
        raise DistributionError(f"calibration report {path}: no \"estimates\" object")
    out = {}
    for name, estimate in estimates.items():
        where = f"calibration report {path}: estimates.{name}"
        if not isinstance(estimate, dict):
            raise DistributionError(f"{where}: expected {{\"value\", \"unit\", \"interval95\"}}, got {estimate!r}")
        value, unit, interval = estimate.get("value"), estimate.get("unit", ""), estimate.get("interval95")
        if not is_finite_number(value):
            raise DistributionError(f"{where}.value: {value!r} is not a finite number")
        if not isinstance(unit, str):
            raise DistributionError(f"{where}.unit: {unit!r} is not text")
        if not (isinstance(interval, list) and len(interval) == 2 and all(map(is_finite_number, interval))):
            raise DistributionError(f"{where}.interval95: {interval!r} is not [low, high]")
        low, high = interval
        if not low < high:
            raise DistributionError(f"{where}.interval95: low {low!r} must be < high {high!r}")
        if not low <= value <= high:
            raise DistributionError(f"{where}: value {value!r} {unit} is outside its interval95 [{low!r}, {high!r}]")
        out[name] = (float(value), unit, (float(low), float(high)))
    return out


def report_distribution(value: float, low: float, high: float) -> Normal:
    """The normal distribution a 95 % interval stands for: mean `value`, sd from the interval's
    half-width (the mean of the two halves where the interval is not centred)."""
    return Normal(value, 0.5 * (high - low) / NORMAL_95)


def is_finite_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)

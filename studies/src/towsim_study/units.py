"""Numbers with unit suffixes at the edges of a study (the `towsim` command line's suffixes),
converted to SI; everything inside a study is SI."""

import math

KNOT = 1852.0 / 3600.0  # m/s
FOOT = 0.3048  # m
POUND_FORCE = 4.4482216152605  # N
DEGREE = math.pi / 180.0  # rad

# What a quantity measures -> {suffix: factor to SI}; "" is the SI unit itself.
SUFFIXES = {
    "speed": {"": 1.0, "m/s": 1.0, "kn": KNOT, "kt": KNOT, "knot": KNOT, "knots": KNOT},
    "length": {"": 1.0, "m": 1.0, "ft": FOOT, "feet": FOOT},
    "angular rate": {"": 1.0, "rad/s": 1.0, "deg/s": DEGREE},
    "angle": {"": 1.0, "rad": 1.0, "deg": DEGREE},
    "time": {"": 1.0, "s": 1.0},
    "force": {"": 1.0, "N": 1.0, "lbf": POUND_FORCE},
    "temperature": {"": 1.0, "K": 1.0},  # degF and degC have offsets: see `to_si`
    "number": {"": 1.0, "-": 1.0},
}

# The FMU's unit names (modelDescription.xml) -> the quantity they measure.
QUANTITY_OF_UNIT = {
    "m/s": "speed",
    "m": "length",
    "rad/s": "angular rate",
    "rad": "angle",
    "s": "time",
    "N": "force",
    "K": "temperature",
    "": "number",
}


class UnitError(ValueError):
    """A value whose number or unit does not fit the quantity."""


def allowed(quantity: str) -> str:
    names = [unit for unit in SUFFIXES[quantity] if unit not in ("", "-")]
    if quantity == "temperature":
        names += ["degF", "degC"]
    return ", ".join(names) if names else "a bare number"


def to_si(value, quantity: str) -> float:
    """`value` (a number, taken as SI, or text such as "15kn", "520ft", "1deg/s") in SI.

    Raises `UnitError` naming the text and the units allowed for `quantity`."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise UnitError(f"{value!r} is not a number (allowed: a number or text such as '15kn')")
    if isinstance(value, (int, float)):
        number, unit = float(value), ""
    else:
        number, unit = split_number(value)
    if quantity == "temperature" and unit in ("degF", "degC"):
        kelvin = (number - 32.0) * 5.0 / 9.0 + 273.15 if unit == "degF" else number + 273.15
        return checked_finite(kelvin, value)
    factors = SUFFIXES[quantity]
    if unit not in factors:
        raise UnitError(f"unknown unit '{unit}' in '{value}' (allowed for a {quantity}: {allowed(quantity)})")
    return checked_finite(number * factors[unit], value)


def split_number(text: str) -> tuple:
    """'15kn' -> (15.0, 'kn'); an exponent marker followed by a letter starts the unit."""
    text = text.strip()
    end = 0
    while end < len(text) and (text[end].isdigit() or text[end] in ".+-eE"):
        end += 1
    number = text[:end].rstrip("eE")
    try:
        value = float(number)
    except ValueError:
        raise UnitError(f"'{text}' does not start with a number") from None
    return value, text[len(number):].strip()


def checked_finite(number: float, shown) -> float:
    if not math.isfinite(number):
        raise UnitError(f"'{shown}' is not a finite number")
    return number

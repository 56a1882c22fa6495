"""What the FMU declares (modelDescription.xml): its variables, their units and the integer
codes of its choice parameters."""

import re
from dataclasses import dataclass, field

from fmpy import read_model_description

from .units import QUANTITY_OF_UNIT

# The codes of the choice parameters as the FMU documents them; used only where the
# modelDescription.xml declares a choice parameter as a plain Integer without naming its codes.
DOCUMENTED_CODES = {
    "mode": {"fast": 1, "accurate": 2, "dynamic": 3},
    "turnRateSource": {"heading": 1, "yawRate": 2},
    "fastHeadingDifference": {"paperDegree2": 1, "paperDegree4": 2, "table": 3},
}


@dataclass(frozen=True)
class Variable:
    name: str
    value_reference: int
    causality: str
    type: str  # Real, Integer, Enumeration, Boolean, String
    unit: str
    start: object
    codes: dict = field(default_factory=dict)  # item name -> integer code (choice parameters)

    @property
    def quantity(self) -> str:
        return QUANTITY_OF_UNIT.get(self.unit, "number")


class Interface:
    """The variables of one FMU (a .fmu file or its unpacked directory)."""

    def __init__(self, fmu):
        description = read_model_description(str(fmu))
        self.guid = description.guid
        self.model_identifier = description.coSimulation.modelIdentifier
        self.variables = {}
        for v in description.modelVariables:
            codes = {}
            if v.declaredType is not None and getattr(v.declaredType, "items", None):
                codes = {item.name: int(item.value) for item in v.declaredType.items}
            elif v.type in ("Integer", "Enumeration"):
                codes = codes_in_description(v.description) or DOCUMENTED_CODES.get(v.name, {})
            self.variables[v.name] = Variable(
                name=v.name,
                value_reference=v.valueReference,
                causality=v.causality,
                type=v.type,
                unit=v.unit or (v.declaredType.unit if v.declaredType is not None else "") or "",
                start=v.start,
                codes=codes,
            )

    def code(self, name: str, item: str) -> int:
        """The integer code of `item` of the choice parameter `name`."""
        codes = self.variables[name].codes
        if item not in codes:
            raise KeyError(f"{name} has no item '{item}' (allowed: {', '.join(codes)})")
        return codes[item]

    def value_reference(self, name: str) -> int:
        return self.variables[name].value_reference


def codes_in_description(description) -> dict:
    """Codes written into a description as "1 = fast, 2 = accurate" or "fast (1)"."""
    text = description or ""
    found = {name: int(code) for code, name in re.findall(r"\b(\d+)\s*[=:]\s*([A-Za-z]\w*)", text)}
    found.update({name: int(code) for name, code in re.findall(r"\b([A-Za-z]\w*)\s*\((\d+)\)", text)})
    return found

"""The FMU's choice parameters are set by their integer codes, read from modelDescription.xml
(an Enumeration's items, or the codes an Integer's description names)."""

from conftest import ROOT
from towsim_study.interface import Interface, codes_in_description

# docs/interface.md, Parameters.
CODES = {
    "mode": {"fast": 1, "accurate": 2, "dynamic": 3},
    "turnRateSource": {"heading": 1, "yawRate": 2},
    "fastHeadingDifference": {"paperDegree2": 1, "paperDegree4": 2, "table": 3},
}


def test_the_committed_model_description_gives_the_documented_codes():
    interface = Interface(ROOT / "modelDescription" / "modelDescription.xml")
    assert {name: interface.variables[name].codes for name in CODES} == CODES


def test_codes_named_in_an_integers_description_are_read():
    text = "how it is computed: 1 = fast (the metamodel); 2 = accurate (steady solves); 3 = dynamic"
    assert codes_in_description(text) == CODES["mode"]
    assert codes_in_description("the paper's form A + B log10 U (degree 2)") == {}

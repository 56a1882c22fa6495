"""The default system shipped with towsim-study is the one `towsim default-system` prints."""

import os
import subprocess
import tomllib
from pathlib import Path

from conftest import ROOT
from towsim_study.system_file import BaseSystem


def test_the_shipped_default_system_is_towsims():
    cli = Path(os.environ.get("TOWSIM_CLI", ROOT / "target" / "debug" / "towsim"))
    printed = subprocess.run([str(cli), "default-system"], check=True, capture_output=True, text=True).stdout
    assert BaseSystem.default().tree == tomllib.loads(printed), (
        "studies/src/towsim_study/default-system.toml differs from `towsim default-system`: regenerate it with "
        "`cargo run --bin towsim -- default-system > studies/src/towsim_study/default-system.toml`"
    )

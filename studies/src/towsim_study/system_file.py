"""The towed-system file a study starts from, its numeric keys, and the file written for one
run with sampled values in place.

Keys are the paths the system-file loader names in its messages: `cable.normal_drag_coefficient`,
`trailing[1].length`, `body.centre_of_gravity[2]`."""

import re
import tomllib
from importlib import resources

import tomli_w

# `towsim default-system`, shipped with the package (a test checks it against the command).
DEFAULT_SYSTEM = "default-system.toml"
MAX_SYSTEM_FILE_BYTES = 1_000_000


class SystemFileError(ValueError):
    pass


class BaseSystem:
    """A parsed system file and the numeric values it holds, by key path."""

    def __init__(self, text: str, shown: str):
        if len(text) > MAX_SYSTEM_FILE_BYTES:
            raise SystemFileError(f"{shown}: larger than {MAX_SYSTEM_FILE_BYTES} bytes")
        try:
            self.tree = tomllib.loads(text)
        except tomllib.TOMLDecodeError as error:
            raise SystemFileError(f"{shown}: not TOML: {error}") from None
        self.shown = shown
        self.values = dict(numeric_leaves(self.tree, ""))
        # What a study may set: the numbers in the file and the optional keys it leaves out.
        self.keys = set(self.values) | optional_keys(self.tree)

    @classmethod
    def default(cls) -> "BaseSystem":
        text = resources.files(__package__).joinpath(DEFAULT_SYSTEM).read_text(encoding="utf-8")
        return cls(text, "the default system (towsim default-system)")

    @classmethod
    def from_file(cls, path) -> "BaseSystem":
        try:
            with open(path, "rb") as file:
                data = file.read(MAX_SYSTEM_FILE_BYTES + 1)
        except OSError as error:
            raise SystemFileError(f"system file {path}: {error.strerror}") from None
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            raise SystemFileError(f"system file {path}: not UTF-8 text") from None
        return cls(text, str(path))

    def with_values(self, values: dict) -> str:
        """The system file with `values` (key path -> SI number) in place, as TOML."""
        tree = copy_tree(self.tree)
        for key, value in values.items():
            container, last = locate(tree, key)
            container[last] = float(value)
        return tomli_w.dumps(tree)


# Optional numeric keys the loader takes and `towsim default-system` leaves out when unset.
OPTIONAL_SHIP_KEYS = ("towpoint_aft_of_cg", "drift_angle_slope", "drift_angle_intercept")
OPTIONAL_LINE_KEYS = ("axial_stiffness",)


def optional_keys(tree) -> set:
    keys = set()
    if isinstance(tree.get("ship"), dict):
        keys |= {f"ship.{key}" for key in OPTIONAL_SHIP_KEYS}
    lines = ["cable"] if isinstance(tree.get("cable"), dict) else []
    trailing = tree.get("trailing")
    if isinstance(trailing, list):
        lines += [f"trailing[{i}]" for i, line in enumerate(trailing) if isinstance(line, dict)]
    return keys | {f"{line}.{key}" for line in lines for key in OPTIONAL_LINE_KEYS}


def numeric_leaves(node, prefix: str):
    """(key path, value) of every number below `node` (booleans and text are not samplable)."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield from numeric_leaves(value, f"{prefix}.{key}" if prefix else key)
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from numeric_leaves(value, f"{prefix}[{index}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield prefix, float(node)


PATH_PART = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def locate(tree, key: str):
    """The container holding `key` and the index or name of `key` in it."""
    parts = [name if name else int(index) for name, index in PATH_PART.findall(key)]
    container = tree
    for part in parts[:-1]:
        container = container[part]
    return container, parts[-1]


def copy_tree(node):
    if isinstance(node, dict):
        return {key: copy_tree(value) for key, value in node.items()}
    if isinstance(node, list):
        return [copy_tree(value) for value in node]
    return node

#!/usr/bin/env python3
"""Writes the app's two fonts, subsets of egui's default Ubuntu Light and Hack, into
assets/fonts/: Basic Latin, Latin-1 and the Greek letters, plus every non-ASCII character
in the sources' string and character literals (units, symbols, arrows). The full fonts are 0.67 MB of the web app's wasm; the
subsets a small part of that. Needs fontTools (pip install fonttools); run it again when a
source gains a character outside those blocks (tests/app/fonts.rs names such a character).

Usage: scripts/subset-fonts.py
"""

import json
import pathlib
import subprocess
import tempfile

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = pathlib.Path(__file__).resolve().parent.parent

# The Unicode blocks kept whole, as inclusive ranges: what typed numbers, units and names
# need beyond the sources' own characters.
BLOCKS = [
    (0x0020, 0x007E),  # Basic Latin
    (0x00A0, 0x00FF),  # Latin-1 Supplement
    (0x0391, 0x03C9),  # the Greek letters
]

# (source file in epaint_default_fonts, output, new family name). The Ubuntu Font Licence
# asks a modified version that is not substantially changed to keep the original name with
# "derivative X" appended; Hack's licence reserves only "Bitstream" and "Vera".
FONTS = [
    ("Ubuntu-Light.ttf", "ubuntu-light-subset.ttf", "Ubuntu Light derivative fracride"),
    ("Hack-Regular.ttf", "hack-subset.ttf", "Hack derivative fracride"),
]


# The egui release whose default fonts these are subsets of.
DEFAULT_FONTS_CRATE = ("epaint_default_fonts", "0.37.0")


def default_fonts_dir() -> pathlib.Path:
    """The fonts folder of the epaint_default_fonts crate (the app does not depend on it):
    cargo fetches it into its registry for a scratch manifest that names it."""
    name, version = DEFAULT_FONTS_CRATE
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        (scratch / "src").mkdir()
        (scratch / "src" / "lib.rs").write_text("")
        (scratch / "Cargo.toml").write_text(
            '[package]\nname = "fonts-source"\nversion = "0.0.0"\nedition = "2021"\n'
            f'[dependencies]\n{name} = "={version}"\n'
        )
        metadata = json.loads(
            subprocess.check_output(
                ["cargo", "metadata", "--format-version", "1"], cwd=scratch, text=True
            )
        )
    for package in metadata["packages"]:
        if package["name"] == name:
            return pathlib.Path(package["manifest_path"]).parent / "fonts"
    raise SystemExit(f"subset-fonts: cargo did not fetch {name} {version}")


def literal_characters(text: str) -> set[int]:
    """The characters above ASCII in the string and character literals of Rust source `text`
    (what the app can draw; comments are left out). tests/app/fonts.rs reads them alike."""
    found = set()
    i = 0
    in_string = False
    while i < len(text):
        c = text[i]
        if in_string:
            if c == "\\":
                i += 1
            elif c == '"':
                in_string = False
            elif ord(c) > 0x7E:
                found.add(ord(c))
        elif text.startswith("//", i):
            i = text.find("\n", i)
            if i < 0:
                break
        elif c == '"':
            in_string = True
        elif c == "'" and i + 2 < len(text) and text[i + 2] == "'" and ord(text[i + 1]) > 0x7E:
            found.add(ord(text[i + 1]))
        i += 1
    return found


def source_characters() -> set[int]:
    characters = set()
    for path in (ROOT / "src").rglob("*.rs"):
        characters |= literal_characters(path.read_text(encoding="utf-8"))
    return characters


def main() -> None:
    source = default_fonts_dir()
    wanted = {c for low, high in BLOCKS for c in range(low, high + 1)} | source_characters()
    out = ROOT / "assets" / "fonts"
    out.mkdir(parents=True, exist_ok=True)
    for name, target, family in FONTS:
        font = TTFont(source / name)
        options = subset.Options()
        options.layout_features = ["*"]
        options.name_IDs = ["*"]
        options.name_languages = ["*"]
        options.notdef_outline = True
        # egui hints with skrifa, which falls back to its own autohinter without the fonts'
        # bytecode: the instructions and device tables would be a third of the bytes.
        options.hinting = False
        options.drop_tables += ["hdmx", "VDMX", "LTSH"]
        subsetter = subset.Subsetter(options)
        subsetter.populate(unicodes=wanted)
        subsetter.subset(font)
        names = font["name"]
        for record in names.names:
            if record.nameID in (1, 4, 16):
                record.string = family
            elif record.nameID == 6:
                record.string = family.replace(" ", "")
        font.save(out / target)
        kept = len(font.getBestCmap())
        print(f"{target}: {kept} characters, {(out / target).stat().st_size} bytes")
    for licence in ["UFL.txt", "Hack-Regular.txt"]:
        (out / licence).write_bytes((source / licence).read_bytes())


if __name__ == "__main__":
    main()

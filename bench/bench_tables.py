"""What the benchmark table scripts share: reading JSON records grouped by a key, and
replacing a marked block (<!-- NAME --> … <!-- /NAME -->) of docs/performance.md."""
import json
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOC = ROOT / "docs/performance.md"


def grouped_records(paths, key):
    """The JSON records at `paths`, grouped by key(record), in file order within a group."""
    groups = {}
    for path in paths:
        r = json.load(open(path))
        groups.setdefault(key(r), []).append(r)
    return groups


def write_block(name, lines):
    """Replaces the block between <!-- NAME --> and <!-- /NAME --> of docs/performance.md
    with `lines` (appends the block when the markers are not there yet)."""
    doc = DOC.read_text()
    block = f"<!-- {name} -->\n" + "\n".join(lines) + f"\n<!-- /{name} -->"
    if f"<!-- {name} -->" in doc:
        doc = re.sub(rf"<!-- {name} -->.*<!-- /{name} -->", lambda _: block, doc, flags=re.S)
    else:
        doc += "\n" + block + "\n"
    DOC.write_text(doc)

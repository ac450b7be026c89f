#!/usr/bin/env python3
"""Fails when a scenario field is missing from docs/model.md.

Runs `MRCOV scenario --print-default`, flattens the scenario to dotted JSON paths and checks that
each appears in backticks in the model page. Objects are recursed into; an array of objects
stands for its elements as `name[].field` (the page's convention); any other value, arrays of
numbers and points included, is one field.

Usage: model_fields_test.py MRCOV_BINARY MODEL_MD
"""

import json
import subprocess
import sys


def flatten(node, prefix=""):
    """The dotted paths of the leaves of `node`, in order, each once."""
    paths = []
    if isinstance(node, dict):
        for key, value in node.items():
            paths += flatten(value, f"{prefix}.{key}" if prefix else key)
    elif isinstance(node, list) and node and all(isinstance(e, dict) for e in node):
        seen = set()
        for element in node:
            for path in flatten(element, prefix + "[]"):
                if path not in seen:
                    seen.add(path)
                    paths.append(path)
    else:
        paths.append(prefix)
    return paths


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    binary, page = argv[1], argv[2]
    printed = subprocess.run([binary, "scenario", "--print-default"], check=True,
                             capture_output=True, text=True).stdout
    fields = flatten(json.loads(printed))
    with open(page, encoding="utf-8") as f:
        text = f.read()
    missing = [path for path in fields if f"`{path}`" not in text]
    for path in missing:
        print(f"{page}: scenario field `{path}` is not documented")
    print(f"{len(fields) - len(missing)} of {len(fields)} scenario fields documented")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

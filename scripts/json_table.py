#!/usr/bin/python3
"""Markdown table of a JSON object of records: json_table.py FILE FIRST_HEADER KEY[=HEADER] ...

FILE holds one JSON object (or, for the output of a tool that prints text first, the JSON object
on its last line) whose values are records; one row per record, named by its key, one column per
KEY (a dotted path into the record). Numbers are printed as the tool wrote them."""
import json
import sys


def load(path):
    with open(path) as f:
        text = f.read().strip()
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return json.loads(text.splitlines()[-1])


def lookup(record, path):
    for part in path.split("."):
        if not isinstance(record, dict) or part not in record:
            return "-"
        record = record[part]
    return record


def cell(value):
    return json.dumps(value) if isinstance(value, (bool, list, dict)) else str(value)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    data = load(sys.argv[1])
    columns = [c.split("=", 1) if "=" in c else (c, c) for c in sys.argv[3:]]
    print("| " + " | ".join([sys.argv[2]] + [h for _, h in columns]) + " |")
    print("|" + "---|" * (len(columns) + 1))
    for name, record in data.items():
        if isinstance(record, dict):
            cells = [cell(lookup(record, key)) for key, _ in columns]
            print("| " + " | ".join([name] + cells) + " |")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""One page of doc/results/: report_page.py RUN_JSON TITLE PAGE BODY [IMAGE ...]

RUN_JSON is the record a benchmark script writes when it starts (command, commit, machine, start
and end; lib.sh's tmrrt_run_record). Writes PAGE: the title, that record, the markdown of BODY and
the images, which are copied into the folder beside PAGE named like it (paper.md: paper/)."""
import json
import os
import shutil
import sys


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    run_json, title, page, body = sys.argv[1:5]
    images = sys.argv[5:]
    with open(run_json) as f:
        run = json.load(f)
    folder = os.path.splitext(page)[0]
    os.makedirs(os.path.dirname(os.path.abspath(page)), exist_ok=True)
    if images:
        os.makedirs(folder, exist_ok=True)
    lines = [
        f"# {title}",
        "",
        f"Written by `{run['command']}` at commit {run['commit']} on {run['machine']}, "
        f"{run['started']} to {run['finished']} (load average {run['load']} at the start). "
        "Running the command again rewrites this page.",
        "",
    ]
    with open(body) as f:
        lines.append(f.read().rstrip("\n"))
    for image in images:
        name = os.path.basename(image)
        shutil.copyfile(image, os.path.join(folder, name))
        stem = os.path.splitext(name)[0].replace("_", " ")
        lines += ["", f"![{stem}]({os.path.basename(folder)}/{name})"]
    tmp = page + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, page)


if __name__ == "__main__":
    main()

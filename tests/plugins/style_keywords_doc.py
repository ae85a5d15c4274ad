#!/usr/bin/python3
"""The keyword table on each plugin style's doc page equals the style's keyword table in the code.

print_style_keywords (built from the registry, liggghts_plugins/erodem_styles.cpp) prints every
style's keywords as the code declares them (style_keywords.h): keyword, value syntax, units,
default. The doc page of style `KIND NAME` is docs/KIND_NAME.md with '/' as '_' (fix cfd/frozen ->
docs/fix_cfd_frozen.md); its keyword table is the Markdown table with the header
`| keyword | value | units | meaning | default |`. The check: the same keywords, in the same
order, and for each the same value, units and default cells, character for character (the
meaning column is free text). Run by ctest (plugins_style_keywords_doc).
"""
import argparse
import os
import subprocess
import sys

HEADER = ["keyword", "value", "units", "meaning", "default"]


def code_tables(exe):
    """{style: [(keyword, value, units, default)]} from print_style_keywords."""
    out = subprocess.run([exe], capture_output=True, text=True, check=True).stdout
    tables = {}
    for line in out.splitlines():
        style, name, value, units, default, _help = line.split("\t")
        tables.setdefault(style, []).append((name, value, units, default))
    return tables


def cells(line):
    # A '|' inside a cell is written '\|' in the docs.
    body = line.strip().strip("|").replace("\\|", "\0")
    return [c.strip().replace("\0", "|") for c in body.split("|")]


def doc_table(path):
    """[(keyword, value, units, default)] of the keyword table of a doc page."""
    rows, inside = [], False
    with open(path) as f:
        for line in f:
            if not line.lstrip().startswith("|"):
                if inside:
                    break
                continue
            c = cells(line)
            if not inside:
                inside = c == HEADER
                continue
            if set("".join(c)) <= set("-: "):
                continue  # the |---| row
            if len(c) != len(HEADER):
                sys.exit(f"FAIL: {path}: keyword table row with {len(c)} cells: {line.strip()}")
            rows.append((c[0].strip("`"), c[1], c[2], c[4]))
    return rows if inside else None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--print-keywords", required=True, dest="exe")
    p.add_argument("--docs", required=True)
    args = p.parse_args()
    tables = code_tables(args.exe)
    if not tables:
        sys.exit("FAIL: print_style_keywords printed no keyword table")
    problems = []
    for style, rows in tables.items():
        page = os.path.join(args.docs, style.replace(" ", "_").replace("/", "_") + ".md")
        if not os.path.exists(page):
            problems.append(f"{style}: no doc page {page}")
            continue
        doc = doc_table(page)
        if doc is None:
            problems.append(f"{style}: {page} has no table headed | {' | '.join(HEADER)} |")
            continue
        code_names, doc_names = [r[0] for r in rows], [r[0] for r in doc]
        if code_names != doc_names:
            problems.append(f"{style}: keywords in the code {code_names}, in {page} {doc_names}")
        doc_by_name = {r[0]: r for r in doc}
        for row in rows:
            d = doc_by_name.get(row[0])
            if d is None:
                continue
            for i, what in ((1, "value"), (2, "units"), (3, "default")):
                if d[i] != row[i]:
                    problems.append(f"{style} {row[0]}: {what} {row[i]!r} in the code, {d[i]!r} "
                                    f"in {os.path.basename(page)}")
        if not problems:
            print(f"OK {style}: {len(rows)} keywords, values, units and defaults as in "
                  f"{os.path.basename(page)}")
    if problems:
        sys.exit("FAIL:\n  " + "\n  ".join(problems))


if __name__ == "__main__":
    main()

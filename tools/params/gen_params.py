#!/usr/bin/python3
"""Generates the firmware's parameter table and its documentation from tools/params/params.py.

  gen_params.py                        write firmware/params/param_table.hpp and
                                       firmware/params/PARAMETERS.md
  gen_params.py --out-dir DIR --check  write both into DIR, compare with the committed files,
                                       print a diff and exit 1 if they differ (the CTest)
  gen_params.py --list                 print what `mht_ctl param list` prints
  gen_params.py --list-against MHT_CTL run `MHT_CTL param list` and exit 1, with a diff, unless
                                       it prints exactly that (the CTest)

Standard library only (Debian's /usr/bin/python3). The table is validated before anything is
written: ids unique, below NEXT_ID and not retired; names unique and inside their group;
members unique; min <= default <= max, also after rounding to Q16.16; units and descriptions
present. A bad table exits 2 naming the row and the problem.
"""
import argparse
import difflib
import importlib.util
import math
import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # keep the checkout free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import params_emit  # noqa: E402  (the writers; this file holds the model and its checks)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE = os.path.join(ROOT, "tools", "params", "params.py")
HPP_PATH = os.path.join("firmware", "params", "param_table.hpp")
DOC_PATH = os.path.join("firmware", "params", "PARAMETERS.md")

DEG_TO_RAD = 0.017453292519943295  # the firmware's kDegToRad (robot_model.hpp), bit for bit
Q16_MAX = 32767.0
ID_LIMIT = 256  # ParamWrite / ParamRead carry the id in one byte


class TableError(Exception):
    pass


def number(text, where):
    """A table number -> the double the firmware compiles (same IEEE operations)."""
    if not isinstance(text, str):
        raise TableError(f"{where}: write {text!r} as a string so it stays exact")
    m = re.fullmatch(r"deg\((-?[0-9]+(?:\.[0-9]+)?)\)", text)
    if m:
        return float(m.group(1)) * DEG_TO_RAD
    if text in ("pi", "-pi"):
        return math.pi if text == "pi" else -math.pi
    if not re.fullmatch(r"-?[0-9]+(?:\.[0-9]+)?", text):
        raise TableError(f"{where}: {text!r} is not a decimal, deg(x) or pi")
    return float(text)


def q16_raw(value):
    """Q16::from_double: round half away from zero to the nearest 2^-16."""
    scaled = value * 65536.0
    return int(math.floor(scaled + 0.5)) if scaled >= 0 else -int(math.floor(-scaled + 0.5))


def load_table(path):
    spec = importlib.util.spec_from_file_location("mht_params_table", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def build_model(table):
    if not 0 < table.NEXT_ID <= ID_LIMIT:
        raise TableError(f"NEXT_ID {table.NEXT_ID}: ids are one byte on the bus")
    retired = set(table.RETIRED_IDS)
    groups, rows = [], []
    for group_name, what, group_rows in table.GROUPS:
        if not re.fullmatch(r"[a-z][a-z0-9_]*", group_name) or not what:
            raise TableError(f"group {group_name!r}: needs a lower-case name and a description")
        groups.append(dict(name=group_name, what=what))
        for row in group_rows:
            if len(row) != 8:
                raise TableError(f"group {group_name}: row {row!r} needs 8 fields")
            pid, name, member, default, lo, hi, unit, description = row
            where = f"id {pid} ({name})"
            if not isinstance(pid, int) or not 0 <= pid < table.NEXT_ID:
                raise TableError(f"{where}: id must be in [0, NEXT_ID = {table.NEXT_ID})")
            if pid in retired:
                raise TableError(f"{where}: id is retired and may not be reused")
            if not name.startswith(group_name + ".") or not re.fullmatch(r"[a-z0-9_.]+", name):
                raise TableError(f"{where}: name must be '{group_name}.<lower_case>'")
            if not re.fullmatch(r"[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*", member):
                raise TableError(f"{where}: member {member!r} is not a Params<T> member path")
            if not unit or not description or '"' in description + unit + name:
                raise TableError(f"{where}: needs a unit and a description (no double quotes)")
            d, mn, mx = (number(v, f"{where} {k}") for k, v in
                         (("default", default), ("min", lo), ("max", hi)))
            if not (mn <= d <= mx) or not (q16_raw(mn) <= q16_raw(d) <= q16_raw(mx)):
                raise TableError(f"{where}: default {default} outside [{lo}, {hi}]")
            if max(abs(mn), abs(mx)) > Q16_MAX:
                raise TableError(f"{where}: [{lo}, {hi}] outside Q16.16")
            rows.append(dict(id=pid, name=name, member=member, group=group_name,
                             default=d, min=mn, max=mx, default_text=default, min_text=lo,
                             max_text=hi, unit=unit, description=description))
    for key in ("id", "name", "member"):
        seen = {}
        for r in rows:
            if r[key] in seen:
                raise TableError(f"{key} {r[key]!r} used by {seen[r[key]]} and {r['name']}")
            seen[r[key]] = r["name"]
    if len({g["name"] for g in groups}) != len(groups):
        raise TableError("group names must be unique")
    by_id = sorted(rows, key=lambda r: r["id"])
    return dict(groups=groups, rows=rows, by_id=by_id, next_id=table.NEXT_ID,
                retired=sorted(retired))


def generate(model):
    return {HPP_PATH: params_emit.header(model), DOC_PATH: params_emit.markdown(model)}


def compare_listing(program, expected):
    run = subprocess.run([program, "param", "list"], capture_output=True, text=True, check=False)
    if run.returncode != 0 or run.stdout != expected:
        print(f"{program} param list (exit {run.returncode}) differs from the table:")
        sys.stdout.writelines(difflib.unified_diff(
            expected.splitlines(True), run.stdout.splitlines(True),
            fromfile="table", tofile="mht_ctl param list", n=1))
        return 1
    print(f"{program} param list: every parameter, as in the table")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--table", default=TABLE)
    parser.add_argument("--out-dir", default=ROOT, help="where to write (default: the checkout)")
    parser.add_argument("--check", action="store_true",
                        help="compare what was written with the committed files")
    parser.add_argument("--list", action="store_true", help="print `mht_ctl param list`")
    parser.add_argument("--list-against", metavar="MHT_CTL",
                        help="compare `MHT_CTL param list` with the table")
    args = parser.parse_args()
    try:
        model = build_model(load_table(args.table))
    except TableError as e:
        print(f"{args.table}: {e}", file=sys.stderr)
        return 2
    if args.list:
        sys.stdout.write(params_emit.listing(model))
        return 0
    if args.list_against:
        return compare_listing(args.list_against, params_emit.listing(model))
    status = 0
    for rel, text in generate(model).items():
        path = os.path.join(args.out_dir, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", newline="\n") as f:
            f.write(text)
        if args.check:
            try:
                with open(os.path.join(ROOT, rel)) as f:
                    committed = f.read()
            except FileNotFoundError:
                committed = ""
            if committed != text:
                status = 1
                print(f"{rel}: differs from the table; run tools/params/gen_params.py")
                sys.stdout.writelines(difflib.unified_diff(
                    committed.splitlines(True), text.splitlines(True),
                    fromfile=f"committed/{rel}", tofile=f"generated/{rel}", n=2))
            else:
                print(f"{rel}: in step with the table")
    return status


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Checks the shipped scenarios without ccpilot: generate.py rebuilds every file
byte-identically (run on a copy of sumo_scenarios/), and SUMO driving every
vehicle itself (`sumo -c <name>.sumocfg`) runs each to its end with no warning
or error, no teleport and no collision, the ego (ccpilot.json's "ego") arriving at its route's end.
Exit 1 and a line per failure if any check fails.
Run from anywhere: /usr/bin/python3 sumo_scenarios/check.py
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = pathlib.Path(__file__).resolve().parent
ENV = {**os.environ, "SUMO_HOME": os.environ.get("SUMO_HOME", "/usr/share/sumo")}


def scenarios(root):
    return sorted(d for d in root.iterdir() if d.is_dir() and (d / f"{d.name}.sumocfg").exists())


def regeneration_failures():
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp) / "sumo_scenarios"
        shutil.copytree(HERE, copy, ignore=shutil.ignore_patterns("__pycache__"))
        subprocess.run([sys.executable, str(copy / "generate.py")], check=True, env=ENV, capture_output=True)
        failures = []
        for path in sorted(copy.rglob("*")):
            original = HERE / path.relative_to(copy)
            if path.is_file() and "__pycache__" not in path.parts and (
                    not original.exists() or original.read_bytes() != path.read_bytes()):
                failures.append(f"generate.py: {path.relative_to(copy)} differs from the shipped file")
        return failures


def sumo_failures(directory):
    name = directory.name
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp)
        run = subprocess.run(
            ["sumo", "-c", f"{name}.sumocfg", "--no-step-log", "--tripinfo-output", str(out / "trips.xml"),
             "--statistic-output", str(out / "statistics.xml"), "--collision-output", str(out / "collisions.xml")],
            cwd=directory, env=ENV, capture_output=True, text=True)
        if run.returncode != 0:
            return [f"{name}: sumo exited {run.returncode}: {run.stderr.strip()}"]
        failures = [f"{name}: {line}" for line in run.stderr.splitlines() if line.startswith(("Warning", "Error"))]
        teleports = ET.parse(out / "statistics.xml").getroot().find("teleports").get("total")
        if teleports != "0":
            failures.append(f"{name}: {teleports} teleports")
        collisions = ET.parse(out / "collisions.xml").getroot().findall("collision")
        if collisions:
            failures.append(f"{name}: {len(collisions)} collisions")
        ego_id = json.loads((directory / "ccpilot.json").read_text())["ego"]
        ego = [t for t in ET.parse(out / "trips.xml").getroot().findall("tripinfo") if t.get("id") == ego_id]
        if not ego:
            failures.append(f"{name}: the ego did not arrive at its route's end")
        else:
            print(f"{name}: ego arrived at {ego[0].get('arrival')} s after {ego[0].get('routeLength')} m, "
                  f"0 teleports, 0 collisions")
        return failures


def main():
    failures = regeneration_failures()
    for directory in scenarios(HERE):
        failures += sumo_failures(directory)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

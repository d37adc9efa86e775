#!/usr/bin/python3
"""Writes the manifest of a restart point for the files as they are (tests only).

    sign_restart_point.py FOLDER TIME

FOLDER/TIME.restart and FOLDER/TIME.coupling get their sizes and FNV-1a 64 checksums in
FOLDER/TIME.manifest. The other entries (grains, DEM step and time) are kept from the
manifest there, or made up (1 grain, step 1, the CFD time) if there is none: a test
builds a restart point that passes the file checks, to reach the checks after them.
"""
import os
import sys


def fnv1a64(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


folder, time = sys.argv[1], sys.argv[2]
path = os.path.join(folder, time + ".manifest")
entries = {"format": "soilcfd-restart 1", "cfd_time": time, "dem_time": time,
           "dem_step": "1", "grains": "1"}
if os.path.exists(path):
    for line in open(path):
        if "=" in line and not line.startswith("#"):
            key, value = line.split("=", 1)
            entries[key.strip()] = value.strip()
for role in ("restart", "coupling"):
    name = time + "." + role
    data = open(os.path.join(folder, name), "rb").read()
    entries[role] = f"{name} {len(data)} fnv1a64:{fnv1a64(data):016x}"
with open(path, "w") as f:
    f.write("".join(f"{k} = {v}\n" for k, v in entries.items()))

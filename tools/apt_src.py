#!/usr/bin/python3
"""Prints the deb-src entries (deb822) this machine's apt sources lack for Debian's release.

    apt_src.py [APT_DIR [OWN_FILE]]

APT_DIR (default /etc/apt): read sources.list and sources.list.d/*.list, *.sources, in
one-line or deb822 format. For every enabled `deb` entry of the release (suites named
like the release's codename, e.g. bookworm, bookworm-updates, bookworm-security) that has
no enabled `deb-src` counterpart, prints a `Types: deb-src` stanza with the same URIs,
suites, components and Signed-By. The host is whatever the `deb` lines name (a local
mirror works), never one of this script. OWN_FILE (a name in sources.list.d) is the file
these entries go to: it is left out of the reading, so its content can be rewritten.
Prints nothing when nothing is missing; exits 1 with a message when there is no `deb`
entry for the release at all.
"""
import glob
import os
import re
import sys

apt_dir = sys.argv[1] if len(sys.argv) > 1 else "/etc/apt"
own = sys.argv[2] if len(sys.argv) > 2 else ""


def codename():
    # The os-release next to the apt folder (a copy under test), else the machine's.
    for path in (os.path.join(apt_dir, "..", "os-release"), "/etc/os-release"):
        if os.path.exists(path):
            for line in open(path):
                if line.startswith("VERSION_CODENAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    sys.exit("apt_src.py: no VERSION_CODENAME in /etc/os-release (which Debian release is this?)")


def one_line(path):
    """Entries of a one-line format file: (types, uris, suites, components, options)."""
    for raw in open(path, encoding="utf-8", errors="replace"):
        line = raw.split("#", 1)[0].strip()
        m = re.match(r"^(deb|deb-src)\s+(?:\[([^\]]*)\]\s+)?(\S+)\s+(\S+)\s*(.*)$", line)
        if not m:
            continue
        opts = {}
        for o in (m.group(2) or "").split():
            if "=" in o:
                k, v = o.split("=", 1)
                opts[k.lower()] = v
        fields = {}
        if "signed-by" in opts:
            fields["Signed-By"] = opts["signed-by"]
        if "trusted" in opts:
            fields["Trusted"] = opts["trusted"]
        yield {m.group(1)}, [m.group(3)], [m.group(4)], m.group(5).split(), fields


def deb822(path):
    """Entries of a deb822 file: stanzas separated by blank lines, folded fields kept."""
    text = open(path, encoding="utf-8", errors="replace").read()
    for stanza in re.split(r"\n\s*\n", text):
        fields, key = {}, None
        for line in stanza.splitlines():
            if line.startswith("#"):
                continue
            if line[:1] in (" ", "\t") and key:      # continuation of a folded field
                fields[key] += "\n" + line
                continue
            if ":" in line:
                key, value = line.split(":", 1)
                key = key.strip()
                fields[key] = value.strip()
        low = {k.lower(): v for k, v in fields.items()}
        if not low.get("types") or low.get("enabled", "yes").strip().lower() == "no":
            continue
        keep = {k: v for k, v in fields.items() if k.lower() in ("signed-by", "trusted")}
        yield (set(low["types"].split()), low.get("uris", "").split(),
               low.get("suites", "").split(), low.get("components", "").split(), keep)


entries = []
files = [os.path.join(apt_dir, "sources.list")] + sorted(glob.glob(os.path.join(apt_dir, "sources.list.d", "*")))
for path in files:
    name = os.path.basename(path)
    if not os.path.isfile(path) or name == own:
        continue
    if name == "sources.list" or name.endswith(".list"):
        entries += list(one_line(path))
    elif name.endswith(".sources"):
        entries += list(deb822(path))

release = codename()
ours = lambda suite: suite == release or suite.startswith(release + "-")
have_src = {(u.rstrip("/"), s) for t, uris, suites, _, _ in entries if "deb-src" in t for u in uris for s in suites}
debs = [e for e in entries if "deb" in e[0] and any(ours(s) for s in e[2])]
if not debs:
    sys.exit(f"apt_src.py: no 'deb' entry for Debian {release} in {apt_dir}/sources.list or "
             f"{apt_dir}/sources.list.d/ to take the deb-src entry from; add a deb-src line "
             f"for the archive (or mirror) you use by hand")

stanzas, seen = [], set()
for _, uris, suites, components, fields in debs:
    for uri in uris:
        missing = [s for s in suites if ours(s) and (uri.rstrip("/"), s) not in have_src and (uri, s) not in seen]
        if not missing or not components:
            continue
        seen.update((uri, s) for s in missing)
        lines = ["Types: deb-src", f"URIs: {uri}", f"Suites: {' '.join(missing)}",
                 f"Components: {' '.join(components)}"]
        lines += [f"{k}: {v}" for k, v in fields.items()]
        stanzas.append("\n".join(lines))
print("\n\n".join(stanzas), end="\n" if stanzas else "")

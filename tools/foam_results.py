"""Reading what an OpenFOAM run wrote, for the cases' analysis scripts.

    sys.path.insert(0, TOOLS)       # the folder of this file
    import foam_results
    rows = foam_results.function_object(cfd, "topFlux", "surfaceFieldValue.dat")

function_object() joins a function object's .dat files over its start times (a resumed run
starts a new folder), vectors flattened into columns; internal_field() and
internal_vector_z() read a written field's cell values, labels() a polyMesh list (owner,
neighbour), last_time() finds the latest time folder, probe_points() where a probes
function object's file says its probes are."""
import os
import re


def read_dat(path):
    """Rows of an OpenFOAM function object's .dat file, vectors flattened."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.replace("(", " ").replace(")", " ").split()])
    return rows


def probe_points(path):
    """The (x, y, z) of each probe, from the "# Probe k (x y z)" header of a probes file."""
    points = []
    with open(path) as f:
        for line in f:
            if line.startswith("# Probe"):
                points.append(tuple(float(v) for v in line.split("(")[1].split(")")[0].split()))
    return points


def function_object(cfd, name, filename):
    """The rows of postProcessing/NAME/<start>/FILENAME of the case CFD, in time order."""
    base = os.path.join(cfd, "postProcessing", name)
    rows = []
    for start in sorted(os.listdir(base), key=float):
        rows += read_dat(os.path.join(base, start, filename))
    return rows


def internal_field(path):
    """A scalar field's cell values: a list, the value if uniform, None if neither."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m:
        return [float(v) for v in m.group(2).split()]
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    return None if m is None else float(m.group(1))


def internal_vector_z(path):
    """z components of a vector field's cell values (None if uniform)."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m is None:
        return None
    return [float(v.split()[2]) for v in re.findall(r"\(([^()]*)\)", m.group(2))]


def labels(path):
    """A polyMesh label list (constant/polyMesh/owner, neighbour)."""
    text = open(path).read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    return [int(v) for v in re.search(r"\d+\s*\((.*?)\)", text, re.S).group(1).split()]


def last_time(cfd):
    """The folder of the case's latest time after 0."""
    times = [p for p in os.listdir(cfd) if re.fullmatch(r"[0-9.e+-]+", p) and float(p) > 0]
    return os.path.join(cfd, max(times, key=float))

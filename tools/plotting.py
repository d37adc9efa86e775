"""The plotting preamble of the case and bench scripts, in one place.

    sys.path.insert(0, TOOLS)       # the folder of this file
    import plotting
    plt = plotting.pyplot()         # None when matplotlib is missing: the script goes on
    ...
    plotting.save(fig, path, dpi=130)

pyplot() selects matplotlib's Agg backend (files only: no display is needed, on a cluster
node or in the test suite) before pyplot is imported. save() writes the figure and closes
it. IMG is the folder the committed figures of the cases live in (docs/img/): scripts
that make a figure for the documentation write it there, results of a user's run stay in
its results folder. BENCH_RESULTS (bench/results/) holds each bench's figure beside its
CSV."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
IMG = os.path.join(ROOT, "docs", "img")
BENCH_RESULTS = os.path.join(ROOT, "bench", "results")


def pyplot():
    """matplotlib.pyplot on the Agg backend, or None if matplotlib is not installed."""
    try:
        import matplotlib
    except ImportError:
        return None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, path, dpi=130):
    """Writes FIG to PATH (folders made as needed) and closes it; returns PATH."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return path


def documented(results, smoke=False):
    """True for the run the documentation shows: a full-size run (not --smoke/--quick)
    into a case's own results folder of this checkout (cases/NAME/results). Its figures
    also go to docs/img/; other runs (tests, studies into other folders) leave it alone."""
    path = os.path.realpath(results)
    return (not smoke and os.path.basename(path) == "results" and
            os.path.dirname(os.path.dirname(path)) == os.path.join(os.path.realpath(ROOT), "cases"))


def save_figure(fig, path, doc_name=None, results=None, smoke=False, dpi=130):
    """Writes FIG to PATH, and to docs/img/DOC_NAME when the run whose results folder is
    RESULTS (default: PATH's folder) is the documented one (documented()); closes it.
    Returns the paths written."""
    paths = [path]
    if doc_name and documented(results or os.path.dirname(os.path.abspath(path)), smoke):
        paths.append(os.path.join(IMG, doc_name))
    folder = os.path.dirname(os.path.abspath(paths[0]))
    os.makedirs(folder, exist_ok=True)
    for p in paths:
        fig.savefig(p, dpi=dpi)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return paths

"""traj for Python notebooks: the CLI's answers without starting a process.

    import traj
    traj.summary("scenarios/same_level_si.json")["range"]      # 255.10204081632648
    traj.summary({"launch": {"speed": 50, "angle": 45}})
    rows = traj.run("scenarios/fig6-10_cannon.json", interval=0.1)
    pandas.DataFrame(rows)                                     # columns t, x, y, ...

A scenario is a dict, a JSON string, or the path of a scenario file (str or
pathlib.Path; its relative file names resolve against its directory, as the
CLI's do), or a list of these. Errors raise ScenarioError with the CLI's
one-line message. The module is pure Python over libtraj.so, the C interface
(traj.h, docs/library.md) through ctypes, which releases the GIL during each
call: threads solve in parallel. Standard library only; run() gives numpy
arrays when numpy is installed (python3-numpy), else lists.
"""
import ctypes
import ctypes.util
import json
import os
import pathlib

__all__ = ["ScenarioError", "summary", "run", "version", "library_path"]


class ScenarioError(ValueError):
    """A scenario that is not one, or a file that cannot be read: the CLI's message."""


def _find_library():
    """TRAJ_LIBRARY, else the libtraj.so installed with this package, else the linker's search path."""
    explicit = os.environ.get("TRAJ_LIBRARY")
    if explicit:
        return explicit
    here = pathlib.Path(__file__).resolve().parent
    # installed: <prefix>/lib/python3/dist-packages/traj -> <prefix>/lib
    if len(here.parents) > 2:
        for name in ("libtraj.so", "libtraj.so.0"):
            if (here.parents[2] / name).exists():
                return str(here.parents[2] / name)
    found = ctypes.util.find_library("traj")
    if found:
        return found
    raise ImportError("traj: libtraj.so not found: set TRAJ_LIBRARY to its path, or install traj (cmake --install)")


library_path = _find_library()
_lib = ctypes.CDLL(library_path)
_text = ctypes.c_void_p  # a char * to release with traj_free (c_char_p would lose the pointer)
for _name, _args in (("traj_summary", [ctypes.c_char_p, ctypes.POINTER(_text)]),
                     ("traj_summary_file", [ctypes.c_char_p, ctypes.POINTER(_text)]),
                     ("traj_run", [ctypes.c_char_p, ctypes.c_double, ctypes.POINTER(_text)]),
                     ("traj_run_file", [ctypes.c_char_p, ctypes.c_double, ctypes.POINTER(_text)])):
    getattr(_lib, _name).argtypes = _args
    getattr(_lib, _name).restype = _text
_lib.traj_free.argtypes = [_text]
_lib.traj_free.restype = None
_lib.traj_version.argtypes = []
_lib.traj_version.restype = ctypes.c_char_p


def version():
    """The library's version, "0.1.0"."""
    return _lib.traj_version().decode()


def _call(function, *args):
    error = _text()
    out = function(*args, ctypes.byref(error))
    try:
        if not out:
            message = ctypes.string_at(error.value).decode() if error.value else "traj: unknown error"
            raise ScenarioError(message)
        return ctypes.string_at(out).decode()
    finally:
        _lib.traj_free(out)
        _lib.traj_free(error)


def _is_path(scenario):
    if isinstance(scenario, os.PathLike):
        return True
    return isinstance(scenario, str) and not scenario.lstrip().startswith(("{", "["))


def _text_of(scenario):
    if isinstance(scenario, dict):
        return json.dumps(scenario)
    if isinstance(scenario, str):
        return scenario
    raise TypeError(f"traj: a scenario is a dict, a JSON string or a path, not {type(scenario).__name__}")


def _one_summary(scenario):
    if _is_path(scenario):
        text = _call(_lib.traj_summary_file, os.fsencode(scenario))
    else:
        text = _call(_lib.traj_summary, _text_of(scenario).encode())
    records = [json.loads(line) for line in text.splitlines() if line]
    return records[0] if len(records) == 1 else records


def summary(scenario):
    """The summary `traj summary` prints, as a dict (a list of dicts for a list, or for a file of several)."""
    if isinstance(scenario, (list, tuple)):
        if scenario and all(isinstance(s, dict) for s in scenario):
            # One call for the lot: solved together, in SIMD lanes where they allow, as traj summary does.
            text = _call(_lib.traj_summary, json.dumps(list(scenario)).encode())
            return [json.loads(line) for line in text.splitlines() if line]
        return [_one_summary(s) for s in scenario]
    return _one_summary(scenario)


def _columns(rows):
    names = []
    for row in rows:
        for key in row:
            if key not in names:
                names.append(key)
    cols = {name: [row.get(name) for row in rows] for name in names}
    try:
        import numpy
    except ImportError:
        return cols
    return {name: (numpy.array(v, dtype=object) if name in ("event", "scenario") else numpy.array(v, dtype=float))
            for name, v in cols.items()}


def run(scenario, interval=None, with_summary=False):
    """The trajectory of `traj run`: a dict of columns (t, x, y, ..., as the CSV's header), numpy arrays
    when numpy is there. interval: seconds between rows (None: the scenario's, else the CLI's default).
    with_summary=True returns (columns, summary dict). A file or list of several gives a list."""
    if isinstance(scenario, (list, tuple)):
        return [run(s, interval, with_summary) for s in scenario]
    dt = 0.0 if interval is None else float(interval)
    if _is_path(scenario):
        text = _call(_lib.traj_run_file, os.fsencode(scenario), dt)
    else:
        text = _call(_lib.traj_run, _text_of(scenario).encode(), dt)
    out = []
    for line in text.splitlines():
        if not line:
            continue
        record = json.loads(line)
        cols = _columns(record["trajectory"])
        out.append((cols, record["summary"]) if with_summary else cols)
    return out[0] if len(out) == 1 else out

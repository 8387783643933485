"""DTES mission analysis from Python: the ``dtes`` program's analyses, on the same code.

The C++ extension ``_dtes`` links the CLI library, so every call here runs exactly the code the ``dtes``
executable runs: the same mission loader and validation, the same analysis registry, the same JSON.

Quick start::

    import dtes
    m = dtes.Mission.load("mission_configs/dtes_baseline.json", set={"/deployment/output_interval_s": 5})
    r = m.results()                         # every analysis the mission describes, typed
    r.deployment.max_tension_N              # a float, its unit in its name
    r.deployment.verdict.level              # "nominal" / "marginal" / "fails"
    r.lifetime.by_length["lifetime_days"]   # a NumPy array (a table's column)
    r.lifetime.history.time_days            # a NumPy array (a series)
    s = m.deployment_series()               # NumPy arrays: t_s, length_m, tension_N, theta_rad, ...
    t = dtes.sweep(m, vary={"/tether/diameter_m": [1e-4, 2e-4]}, analyses=["debris"], as_table=True)
    t["debris.cuts_per_day"]                # a column as a NumPy array; t.to_dataframe() with pandas

What each call returns:

* ``Mission.load(path, set=None)`` / ``Mission.from_dict(d, ...)``: a validated mission (``set`` is the CLI's
  ``--set``: {JSON pointer: value}; None removes the field).
* ``Mission.run(*names)``: the dict ``dtes <command> --json`` prints (``{"schema", "mission", "<analysis>": ...}``).
* ``Mission.results(*names)``: the same run as a :class:`Results` (typed: floats, NumPy arrays, :class:`Table`).
* ``sweep(...)``, ``dispersion(...)``: the CLI's trade-study engine; rows as dicts, a NumPy structured array
  (``as_array=True``) or a :class:`Table` (``as_table=True``, with ``to_dataframe()`` when pandas is present).
* ``optimize(problem)``: ``dtes optimize`` (NLopt / pagmo2), the summary and every evaluation.

Bad input raises ``dtes.InputError`` (a ``ValueError``) with ``.path`` (the JSON pointer, or ``LINE[:COLUMN]`` of a
text file), ``.source`` (the file, or the name given to a dict) and ``.message``.

Long calls report their progress on ``sys.stderr`` (a bar on a terminal, a line every ~10 s elsewhere, as the CLI
does; ``set_quiet(True)`` silences it) and stop on Ctrl-C: the running loops are cancelled within one piece of
work (a sweep point, a Monte Carlo chunk), nothing half-written is left, and KeyboardInterrupt is raised.
"""
import json
import os

from . import _arguments, _dtes
from ._dtes import InputError
from .results import Results, Section, Table

__all__ = ["Mission", "InputError", "Results", "Section", "Table", "sweep", "dispersion", "optimize", "set_quiet"]
__version__ = _dtes.__version__  # the project's version (CMake's project(VERSION)), as `dtes --version` says


def _input_error_init(self, *args, path="", source="", message=None):
    """InputError raised from Python (or made by hand) has the attributes the C++ errors carry, empty by default."""
    ValueError.__init__(self, *args)
    self.path = path
    self.source = source
    self.message = message if message is not None else (str(args[0]) if args else "")


InputError.__init__ = _input_error_init


def set_quiet(quiet=True):
    """No progress on sys.stderr from now on (False: progress again), for the whole process, as the CLI's --quiet.
    Returns the previous setting."""
    if not isinstance(quiet, bool):
        raise TypeError(f"set_quiet: expected True or False, got {quiet!r}")
    previous = _dtes._quiet()
    _dtes._set_quiet(quiet)
    return previous


def _assignments(overrides):
    """{pointer: value} as the CLI's --set strings ("PTR=JSON"); a value None removes the field."""
    if not overrides:
        return []
    if not isinstance(overrides, dict):
        raise TypeError("set: expected a dict {json_pointer: value}")
    # Each value checked as a mission dict is (no bytes, no cycles, nesting limited), then written as JSON text.
    return [f"{_arguments.pointer('set', ptr)}={_dtes._json_text(value, _arguments.key('set', ptr))}"
            for ptr, value in overrides.items()]


class Mission:
    """A mission parsed and validated completely (as ``dtes validate`` does); immutable.

    Make one with ``Mission.load(path)`` or ``Mission.from_dict(d)``; ``with_set({pointer: value})`` gives a changed
    copy (validated again). Run analyses with ``run(*names)`` (the ``--json`` dict) or ``results(*names)`` (typed:
    ``results().deployment.max_tension_N``); ``deployment_series()`` gives the time series as NumPy arrays. The
    analyses are those of ``dtes`` (its registry: ``dtes --help`` names them; ``analyses`` lists the ones this
    mission describes)."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, path, set=None):
        """Read a mission file (tables it names are relative to it); `set` is --set: {pointer: value}."""
        return cls(_dtes._Mission.load(_arguments.file_name(path), _assignments(set)))

    @classmethod
    def from_dict(cls, document, set=None, source="<dict>", mission_dir="."):
        """A mission from a dict; `source` names it in errors (None: the default "<dict>", as None is "not given" for
        the other arguments), `mission_dir` resolves the files it names.

        The dict must be plain JSON: str keys; str, int, finite float, bool, None, list and dict values, nested at
        most 64 deep (a self-referential dict is refused); bytes and other types raise InputError naming the path.
        NumPy values count as the Python values their tolist() gives (np.bool_ a bool, an array a list).
        `mission_dir` is made absolute now, so a later os.chdir does not change which tables the mission reads."""
        return cls(_dtes._Mission.from_json(document, _arguments.source_name(source),
                                            _arguments.file_name(mission_dir), _assignments(set)))

    def with_set(self, set):
        """The same mission with fields overridden ({pointer: value}; None removes), validated again."""
        return Mission(_dtes._Mission.from_json(self.document, _arguments.file_name(self.source),
                                                _arguments.file_name(self.mission_dir), _assignments(set)))

    @property
    def document(self):
        """The mission JSON as a dict (after overrides)."""
        return self._core.document

    @property
    def source(self):
        """The file the mission was read from, or the name given to its dict (errors name it)."""
        return self._core.source

    @property
    def mission_dir(self):
        """The directory the files the mission names (tables, space weather) are relative to."""
        return self._core.mission_dir

    @property
    def name(self):
        """The mission's name (/name), as reports and CSVs carry it."""
        return self._core.name

    @property
    def analyses(self):
        """The analyses this mission describes (sections present), in report order."""
        return self._core.analyses

    def run(self, *analyses):
        """Run the named analyses (none: every one the mission describes, like ``dtes report``).

        Returns the dict ``dtes <command> --json`` prints: {"schema", "mission", "<analysis>": {...}}."""
        return self._core.run(_arguments.analysis_names("run", analyses))

    def results(self, *analyses):
        """Run the named analyses (none: every one the mission describes) and return a typed :class:`Results`:
        ``results().lifetime.lifetime_days`` (a float), ``.lifetime.by_length`` (a :class:`Table`),
        ``.deployment.verdict.checks`` (a Table), series as NumPy arrays; ``.json`` is the dict ``run`` returns."""
        return Results(self._core.run(_arguments.analysis_names("results", analyses)))

    def deployment_series(self):
        """The deployment's time series (paper's frame) as a dict of NumPy arrays, named as in ``dtes deploy --csv``:
        t_s, x1_m … z2_m, vx1_m_s … vz2_m_s, free_length_m, length_m, tension_N, theta_rad, phi_rad,
        damper_extension_m. Each call runs the deployment again (milliseconds for the baseline)."""
        return self._core.deployment_series()

    def __repr__(self):
        return f"dtes.Mission({self.name!r}, source={self.source!r}, analyses={self.analyses})"


def _require_mission(mission):
    """A sweep's or dispersion's `mission` argument is a Mission (a str or None failed on its ._core)."""
    if not isinstance(mission, Mission):
        raise TypeError(f"mission: expected a dtes.Mission (Mission.load(path) or Mission.from_dict(d)), got "
                        f"{type(mission).__name__}")


def _set_not_swept(overrides, **inputs):
    """A field both in `set` and in `vary` or `sample` has two values: the axis or the draw replaced the set one at
    every point, silently (the CLI refuses --set with --vary or --sample on one field)."""
    for ptr in overrides or {}:
        for argument, given in inputs.items():
            if given and ptr in given:
                raise InputError(f"{_arguments.key('set', ptr)}: the field is also in {_arguments.key(argument, ptr)}, "
                                 f"which would replace the set value at every point: give it one way",
                                 path=ptr, source="", message=f"the field is also in {argument}")


def _cell(column, text):
    if text == "":
        return float("nan")  # an analysis that gave no such figure at this point
    return int(text) if column in ("point", "sample") else float(text)


def _records(header, rows, as_array, as_table):
    """The rows as dicts, a NumPy structured array or a Table (the integer columns "point" and "sample")."""
    records = [{c: _cell(c, v) for c, v in zip(header, row)} for row in rows]
    if as_table:
        return Table(records, header)
    if not as_array:
        return records
    import numpy as np  # only here and in deployment_series: `import dtes` itself needs no NumPy

    dtype = [(c, np.int64 if c in ("point", "sample") else np.float64) for c in header]
    return np.array([tuple(r[c] for c in header) for r in records], dtype=dtype)


def sweep(mission, vary, analyses=None, set=None, threads=0, as_array=False, as_table=False, columns=None,
          max_hours=24):
    """A trade study with the CLI's sweep engine (``dtes sweep``): the cartesian grid of `vary`, first axis slowest.

    vary: {pointer: [values]} or {pointer: "FROM:TO:N" / "log:FROM:TO:N"} (the --vary forms; at least one axis).
    analyses: a list of names (default: those the mission describes; stability only when named). set: --set
    overrides. columns: a list of the result columns to keep, as ``--columns`` (a prefix keeps those below it; the
    points compute only what they need); default every one. threads: 0 (every core) or [1, 1024], as --threads.
    max_hours: as --max-hours (default 24; 0: no limit): a sweep whose first point, timed, says the whole would take
    longer is refused before the others run.
    Returns one dict per grid point (columns as in the CSV: "point", the swept fields, "deployment.max_tension_N",
    …; numbers as the CSV writes them, 10 significant digits), with as_array=True a NumPy structured array, or with
    as_table=True a :class:`Table` (columns in the CSV's order; ``table[column]`` a NumPy array; ``to_dataframe()``);
    not both (InputError)."""
    varies = _arguments.varies(vary, required=True)
    names, kept = _arguments.analyses(analyses), _arguments.names("columns", columns)
    n_threads, hours = _arguments.threads(threads), _arguments.hours(max_hours)
    _arguments.row_form(as_array, as_table)
    _require_mission(mission)
    _set_not_swept(set, vary=vary)
    if set:
        mission = mission.with_set(set)
    header, rows = _dtes._sweep(mission._core, varies, names, kept, n_threads, hours)
    return _records(header, rows, as_array, as_table)


def dispersion(mission, sample, samples, seed=1, design="mc", vary=None, success=None, analyses=None, set=None,
               threads=0, as_array=False, as_table=False, columns=None, max_hours=24):
    """A dispersion study with the CLI's sweep engine (``dtes sweep --sample``): `samples` draws (an integer in
    [2, 10000000]) of the inputs `sample` ({pointer: "normal:MU:SIGMA" | "lognormal:MEDIAN:FACTOR" | "uniform:A:B" |
    "triangular:A:MODE:B" | "choice:[a,b,c]"}) at every grid point of `vary` (optional, as for sweep). seed: an
    integer in [0, 2^53 - 1]; design "mc" or "lhs"; success: the trade file's "success" object as a dict.
    Returns (rows, summary): the rows as sweep() returns them (columns "point", the swept fields, "sample", the
    dispersed fields, the results, the "success.*" flags) and the dict `dtes sweep` writes to FILE.summary.json (same
    bytes for the same seed, whatever the threads; its "fingerprint" is empty: there is no CSV). as_array and
    as_table give the rows as sweep() does; columns keeps only those result columns, as for sweep() (the success
    flags are kept whatever it names); threads and max_hours as for sweep()."""
    varies, specs = _arguments.varies(vary, required=False), _arguments.samples_of(sample)
    n = _arguments.integer("samples", samples, _arguments.MIN_SAMPLES, _arguments.MAX_SAMPLES,
                           " (one sample has no spread: no standard deviation, no percentile interval)")
    s = _arguments.integer("seed", seed, 0, _arguments.MAX_SEED, " (2^53 - 1)")
    if not isinstance(design, str):
        raise TypeError(f"design: expected \"mc\" or \"lhs\", got {design!r}")
    names, kept = _arguments.analyses(analyses), _arguments.names("columns", columns)
    n_threads, hours = _arguments.threads(threads), _arguments.hours(max_hours)
    _arguments.row_form(as_array, as_table)
    success_text = _dtes._json_text(success, "success") if success is not None else ""
    _require_mission(mission)
    _set_not_swept(set, vary=vary, sample=sample)
    if set:
        mission = mission.with_set(set)
    header, rows, summary = _dtes._dispersion(mission._core, varies, specs, n, s, design, success_text, names, kept,
                                              n_threads, hours)
    return _records(header, rows, as_array, as_table), json.loads(summary)


def optimize(problem, threads=0, out=None, max_hours=24):
    """Design optimization with the CLI's engine (``dtes optimize``): `problem` is an optimization file's path or its
    content as a dict (schema "dtes-optimize/1"; a dict's "mission" is relative to the current directory). Each
    design runs exactly as a sweep point. out: also write the directory ``dtes optimize --out`` writes (the report
    named after the file's stem, as the CLI names it; report.md etc. for a dict). threads: 0 (every core) or [1, 1024].
    max_hours: as --max-hours (default 24; 0: no limit): a budget whose first designs, timed, say it would take longer
    is refused (InputError) before the rest runs.

    Returns a dict: the summary ``optimization.json`` holds ("best", "pareto", "constraints", "stop_reason", …), plus
    "evaluations" (one dict per design run, the CSV's columns) and, for two objectives, "front": NumPy arrays of the
    Pareto set ({"design": {pointer: array}, "objectives": {result: array}}, ordered by the first objective)."""
    # A file is read by the CLI's reader (duplicate keys, NaN and syntax errors refused at FILE:LINE:COLUMN, as
    # `dtes optimize FILE`); a dict is checked as a mission dict is. A dict's report is report.md etc. (not
    # optimization.*: optimization.json is the summary, which the report's own JSON would overwrite).
    if isinstance(problem, (str, bytes, os.PathLike)):
        file, document = _arguments.file_name(problem), None
        stem = os.path.splitext(os.path.basename(os.fsdecode(problem)))[0]
    elif isinstance(problem, dict):
        file, document, stem = "<dict>.json", problem, "report"
    else:  # None read a file "<dict>.json" ("cannot open"); a list was called "<dict>.json" too
        raise TypeError(f"problem: expected an optimization file's path or its content as a dict, got "
                        f"{type(problem).__name__}")
    out_dir = _arguments.output_name("out", out)
    summary, columns, rows = _dtes._optimize(document, file, _arguments.file_name(stem), _arguments.threads(threads),
                                             out_dir, _arguments.hours(max_hours))
    summary["evaluations"] = [{c: _cell(c, v) for c, v in zip(columns, row)} for row in rows]
    if "pareto" in summary:
        import numpy as np

        front = summary["pareto"]
        summary["front"] = {
            "design": {p: np.array([d["design"][p] for d in front]) for p in (front[0]["design"] if front else {})},
            "objectives": {k: np.array([d["objectives"][k] for d in front], dtype=float)
                           for k in (front[0]["objectives"] if front else {})},
        }
    return summary

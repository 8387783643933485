"""The arguments of sweep(), dispersion() and optimize() checked as the CLI checks its options, before anything runs.

Python would otherwise coerce what the CLI refuses: int(2.7) is 2 samples, int("3") is 3, float(True) is a swept 1.0,
and a str where a list is due iterates as its characters. Each refusal names the argument as the Python call wrote it
and what was expected (``samples=2.7: expected an integer in [2, 10000000]``, ``vary["/tether/diameter_m"]: no
values``), never the CLI's option (--samples, --vary) the Python user did not type. The C++ side words its own
refusals of these arguments the same way (libdtes/include/dtes/input_wording.hpp: ``set["/tether/diameter_m"] = -1:
...``, ``columns[0] "deployment.nosuch": ...``, ``max_hours=H``)."""
import numbers
import os

from ._dtes import InputError

MAX_THREADS = 1024                # dtes::kMaxThreads (--threads, $DTES_THREADS)
MIN_SAMPLES = 2                   # cli::kMinSamples (--samples): one sample has no spread
MAX_SAMPLES = 10_000_000          # cli::kMaxSamples (--samples)
MAX_SEED = 9_007_199_254_740_991  # dtes::kMaxSeed (--seed, every seed): 2^53 - 1
MAX_HOURS = 1e6                   # --max-hours


def _error(argument, value, expected):
    return InputError(f"{argument}={value!r}: expected {expected}", path="", source="", message=f"expected {expected}")


def integer(argument, value, lo, hi, note=""):
    """An int (or a NumPy integer) in [lo, hi]; a bool, a float (even 3.0) or a str is refused, as the CLI refuses
    "--samples 2.7" and "--seed -1". `note` follows the range in the message."""
    expected = f"an integer in [{lo}, {hi}]{note}"
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise _error(argument, value, expected)
    if not lo <= int(value) <= hi:
        raise _error(argument, value, expected)
    return int(value)


def threads(value):
    """0 (the default: every core, or $DTES_THREADS) or a count in [1, 1024], as --threads."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool) and int(value) == 0:
        return 0
    return integer("threads", value, 1, MAX_THREADS)


def hours(value):
    """--max-hours: a finite number of hours in [0, 1e6]; 0 is no limit."""
    expected = "a number of hours in [0, 1000000] (0: no limit)"
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _error("max_hours", value, expected)
    h = float(value)
    if not 0 <= h <= MAX_HOURS:  # NaN fails both comparisons
        raise _error("max_hours", value, expected)
    return h


def names(argument, value):
    """A list of str (analyses, columns); None is none. A bare str would iterate as its characters."""
    if value is None:
        return []
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{argument}: expected a list of names, got the str {value!r} (write [{value!r}])")
    out = list(value)
    for v in out:
        if not isinstance(v, str):
            raise TypeError(f"{argument}: expected a list of names (str), got {v!r}")
    return out


def _once_each(out, call):
    """Each analysis named once, as the CLI's --analyses and --only refuse a repeat ('--only: analysis "debris" is
    named twice in "debris,debris"'); `call` is the argument as the call wrote it (analyses=[...], run(...))."""
    for i, v in enumerate(out):
        if v in out[:i]:
            what = f'analysis "{v}" is named twice (each analysis once)'
            raise InputError(f"{call}: {what}", path="", source="", message=what)
    return out


def analyses(value):
    """sweep()'s and dispersion()'s `analyses`: names() of analyses, each once."""
    out = names("analyses", value)
    return _once_each(out, f"analyses={out!r}")


def analysis_names(method, value):
    """Mission.run(*names) / results(*names): each name a str, each once. A list given as one argument
    (run(["debris"])) or a non-str failed in the extension with "incompatible function arguments" and its C++
    signature."""
    for v in value:
        if isinstance(v, (list, tuple)):
            raise TypeError(f"{method}: expected analysis names as separate arguments ({method}('debris', "
                            f"'survivability')), got the {type(v).__name__} {v!r} (write {method}(*{v!r}))")
        if not isinstance(v, str):
            raise TypeError(f"{method}: expected analysis names (str), got {v!r}")
    return _once_each(list(value), f"{method}({', '.join(repr(v) for v in value)})")


def row_form(as_array, as_table):
    """The rows' form: dicts, as_array=True a NumPy structured array, as_table=True a Table; both asked for was a
    Table, without a word."""
    if as_array and as_table:
        what = "the rows come as one of them (as_array: a NumPy structured array; as_table: a Table): give one"
        raise InputError(f"as_array={as_array!r} and as_table={as_table!r}: {what}", path="", source="", message=what)


def key(argument, ptr):
    """One entry of a dict argument as the call wrote it: vary["/tether/diameter_m"] (as the C++ side names it)."""
    return f'{argument}["{ptr}"]'


def pointer(argument, ptr):
    """A JSON pointer key of `set`, `vary` or `sample`: each entry goes to the C++ side as the text "PTR=VALUE" (the
    CLI's form), split at the first "=", so a pointer holding "=" would silently address another field."""
    if not isinstance(ptr, str):
        raise TypeError(f"{argument}: expected a JSON pointer (str) as key, got {ptr!r}")
    if "=" in ptr:
        raise InputError(f"{key(argument, ptr)}: a JSON pointer with \"=\" cannot be given (the entry is passed on "
                         f"as PTR=VALUE, split at the first \"=\")", path=ptr, source="",
                         message="a JSON pointer with \"=\"")
    return ptr


def _axis_value(ptr, v):
    """One value of a vary list as the --vary text writes it: an int as itself, a float by repr (exact on reading)."""
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise InputError(f"{key('vary', ptr)}: {v!r} is not a number (expected a list of numbers, or "
                         f"\"FROM:TO:N\")",
                         path=ptr, source="", message=f"{v!r} is not a number")
    if isinstance(v, numbers.Integral):
        return str(int(v))
    return repr(float(v))  # NaN and inf reach the CLI's parser as "nan"/"inf", which refuses them


def varies(value, required):
    """{pointer: [values] or "FROM:TO:N"} as the CLI's --vary strings ("PTR=[a,b]", "PTR=FROM:TO:N"), which the
    CLI's parser reads and a dispersion's summary quotes. `required`: a sweep needs at least one (as dtes sweep)."""
    if value is None:
        value = {}
    if not isinstance(value, dict):
        raise TypeError(f"vary: expected a dict {{json_pointer: [values] or \"FROM:TO:N\"}}, got {type(value).__name__}")
    if required and not value:
        raise InputError("vary: give at least one axis {json_pointer: [values] or \"FROM:TO:N\"} (a sweep is a grid; "
                         "dispersion() draws without one)", path="", source="", message="no axis")
    out = []
    for ptr, values in value.items():
        pointer("vary", ptr)
        if isinstance(values, str):
            out.append(f"{ptr}={values}")
            continue
        if hasattr(values, "tolist"):  # a NumPy array
            values = values.tolist()
        if not isinstance(values, (list, tuple, range)):
            raise TypeError(f"{key('vary', ptr)}: expected a list of numbers or \"FROM:TO:N\", "
                            f"got {type(values).__name__}")
        if len(values) == 0:
            raise InputError(f"{key('vary', ptr)}: no values", path=ptr, source="", message="no values")
        out.append(f"{ptr}=[{','.join(_axis_value(ptr, v) for v in values)}]")
    return out


def samples_of(value):
    """{pointer: "DIST"} as the CLI's --sample strings."""
    if not isinstance(value, dict):
        raise TypeError(f"sample: expected a dict {{json_pointer: \"normal:MU:SIGMA\" ...}}, got {type(value).__name__}")
    out = []
    for ptr, dist in value.items():
        pointer("sample", ptr)
        if not isinstance(dist, str):
            raise TypeError(f"{key('sample', ptr)}: expected a distribution str (\"normal:MU:SIGMA\", ...), "
                            f"got {dist!r}")
        out.append(f"{ptr}={dist}")
    return out


def file_name(path):
    """A path as the bytes the C++ side opens (os.fsencode: a name that is not UTF-8 opens too)."""
    return os.fsencode(path)


def source_name(value):
    """Mission.from_dict's `source`, the name errors give the dict: None is the default "<dict>" (None is "not given"
    for every argument that has a default), a str (or a path) as file_name() gives it. None failed with pybind11's
    "incompatible function arguments" and the C++ signature."""
    if value is None:
        return file_name("<dict>")
    if not isinstance(value, (str, bytes, os.PathLike)):
        raise TypeError(f"source: expected a name for the dict in errors (str), or None, got {type(value).__name__}")
    return file_name(value)


def output_name(argument, path):
    """An output path as file_name() gives it, or b"" for None (no output). An empty name is refused: it wrote
    nothing and said nothing (out="" was taken as no output), where the CLI refuses --out "" naming it."""
    if path is None:
        return b""
    name = file_name(path)
    if not name:
        raise InputError(f"{argument}={path!r}: the name is empty (expected a path)", path="", source="",
                         message="the name is empty (expected a path)")
    return name

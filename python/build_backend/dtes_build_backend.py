"""PEP 517 build backend for the dtes Python module: the project's CMake build, packed into a wheel.

Why in-tree: Debian 12 (the project's only package source) has no scikit-build-core, and the build must not download
anything, so the few steps a wheel needs are written here with the standard library only: configure and build the
`_dtes` target with CMake, then zip the package (the extension, __init__.py and the shipped tables under
dtes/share/dtes, which the extension finds above itself, libdtes io::data_file) with its dist-info (PEP 427).

config settings (pip --config-settings KEY=VALUE): build-dir (default build-pip, relative to the source tree; `build` reuses the
tree scripts/build made), jobs (default: the CPU count).
"""
import base64
import hashlib
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import zipfile

NAME = "dtes"
VERSION = "0.1.0"
ROOT = pathlib.Path(__file__).resolve().parents[2]
SUMMARY = "Mission analysis for small tethered satellites (Python module of the DTES C++ toolkit)"


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    dist_info = pathlib.Path(metadata_directory) / f"{NAME}-{VERSION}.dist-info"
    dist_info.mkdir(parents=True, exist_ok=True)
    (dist_info / "METADATA").write_text(_metadata())
    return dist_info.name


def _metadata():
    return (f"Metadata-Version: 2.1\nName: {NAME}\nVersion: {VERSION}\nSummary: {SUMMARY}\n"
            "Requires-Python: >=3.9\nRequires-Dist: numpy\n")


def _setting(config_settings, key, default):
    value = (config_settings or {}).get(key, default)
    return value[-1] if isinstance(value, list) else value


def _build(config_settings):
    build_dir = pathlib.Path(_setting(config_settings, "build-dir", "build-pip"))
    if not build_dir.is_absolute():
        build_dir = ROOT / build_dir
    jobs = str(_setting(config_settings, "jobs", os.cpu_count() or 1))
    if not (build_dir / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DDTES_BUILD_TESTS=OFF", "-DDTES_BUILD_BENCHMARKS=OFF", "-DDTES_BUILD_PYTHON=ON",
                        f"-DPYTHON_EXECUTABLE={sys.executable}"], check=True, stdout=sys.stderr)
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "_dtes", "-j", jobs], check=True,
                   stdout=sys.stderr)
    package = build_dir / "python" / NAME
    extensions = sorted(package.glob("_dtes*.so"))
    if not extensions:
        raise RuntimeError(f"{package}: the _dtes extension was not built (is pybind11-dev installed?)")
    return package, extensions[0]


def _data_files():
    """(wheel path, source file) of every shipped table: modules/<module>/data/* → dtes/share/dtes/<module>/*."""
    for module_dir in sorted((ROOT / "modules").iterdir()):
        data = module_dir / "data"
        if data.is_dir():
            for f in sorted(data.rglob("*")):
                if f.is_file():
                    yield f"{NAME}/share/dtes/{module_dir.name}/{f.relative_to(data).as_posix()}", f


def _record_line(arcname, payload):
    digest = base64.urlsafe_b64encode(hashlib.sha256(payload).digest()).rstrip(b"=").decode()
    return f"{arcname},sha256={digest},{len(payload)}"


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    package, extension = _build(config_settings)
    tag = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    wheel_name = f"{NAME}-{VERSION}-{tag}-{tag}-{platform}.whl"
    dist_info = f"{NAME}-{VERSION}.dist-info"
    files = [(f"{NAME}/{py.name}", py) for py in sorted(package.glob("*.py"))]  # __init__.py, results.py
    files += [(f"{NAME}/{extension.name}", extension)]
    files += list(_data_files())
    wheel_meta = f"Wheel-Version: 1.0\nGenerator: dtes_build_backend\nRoot-Is-Purelib: false\nTag: {tag}-{tag}-{platform}\n"
    out = pathlib.Path(wheel_directory) / wheel_name
    tmp = out.with_suffix(".tmp")
    records = []
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for arcname, source in files:
            payload = source.read_bytes()
            z.writestr(arcname, payload)
            records.append(_record_line(arcname, payload))
        for arcname, text in ((f"{dist_info}/METADATA", _metadata()), (f"{dist_info}/WHEEL", wheel_meta),
                              (f"{dist_info}/top_level.txt", f"{NAME}\n")):
            z.writestr(arcname, text)
            records.append(_record_line(arcname, text.encode()))
        records.append(f"{dist_info}/RECORD,,")
        z.writestr(f"{dist_info}/RECORD", "\n".join(records) + "\n")
    shutil.move(tmp, out)  # a wheel appears whole or not at all
    return wheel_name

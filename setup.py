"""Builds the `kneewalk` wheel: build_ext configures CMake for the Python module alone (the library
layers and the module: no tests, benchmarks, renderers, MPI or command line), builds it, and puts
the module in the package beside python/kneewalk/{__init__.py,__init__.pyi,py.typed}.

    pip install --no-build-isolation .          # offline, in a venv made with --system-site-packages

Environment:
    KNEEWALK_PREBUILT_MODULE=path/to/kneewalk*.so   package this module instead of compiling
                                                    (the packaging test: nothing compiles twice)
    KNEEWALK_CMAKE_ARGS="-D..."                     more arguments for the CMake configure
    CMAKE_BUILD_PARALLEL_LEVEL=N                    compile jobs (default: every core)
The CMake build tree is kept under build-pip/, so a second `pip install .` only relinks.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    """The version of CMakeLists.txt's project(), the one version of the C++ and Python packages."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(kneewalk\s+VERSION\s+([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = Path(self.get_ext_fullpath(ext.name)).resolve()
        prebuilt = os.environ.get("KNEEWALK_PREBUILT_MODULE")
        module = Path(prebuilt) if prebuilt else self.cmake_module()
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module, target)

    def cmake_module(self):
        build = Path(self.build_temp).resolve() / "cmake"
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DKNEEWALK_BUILD_PYTHON=ON", "-DKNEEWALK_BUILD_TESTS=OFF", "-DKNEEWALK_BUILD_BENCH=OFF",
                     "-DKNEEWALK_BUILD_RENDER=OFF", "-DKNEEWALK_BUILD_MPI=OFF", "-DKNEEWALK_BUILD_CLI=OFF",
                     f"-DPython_EXECUTABLE={sys.executable}"]
        if not (build / "CMakeCache.txt").exists() and shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        configure += shlex.split(os.environ.get("KNEEWALK_CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build), "--target", "kneewalk_python", "-j", jobs], check=True)
        built = sorted((build / "python").glob("kneewalk*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one kneewalk*.so in {build / 'python'}, found {built}")
        return built[0]


(ROOT / "build-pip").mkdir(exist_ok=True)
# The package, here rather than in pyproject.toml's [tool.setuptools] (beta in setuptools 66).
setup(
    version=project_version(),
    packages=["kneewalk"],
    package_dir={"": "python"},
    package_data={"kneewalk": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("kneewalk.kneewalk", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # Not build/: that is the CMake build tree of `make build`.
    options={"build": {"build_base": "build-pip"}, "egg_info": {"egg_base": "build-pip"}},
    zip_safe=False,
)

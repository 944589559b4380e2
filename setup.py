"""Builds the culture package's extension with the project's CMake build (pyproject.toml).

The extension is the CMake target _culture (python/CMakeLists.txt), built for the interpreter
running pip, in build/pip; the stdlib folder is installed inside the package (culture/stdlib),
where culture.compile() finds it.
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


def project_version() -> str:
    """The version's one source: project(culture VERSION x.y.z) in CMakeLists.txt."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(culture VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        # CULTURE_BUILD_DIR: an existing build of this tree to build the target in (it keeps
        # its options); by default a build of its own in build/pip.
        build = Path(os.environ.get("CULTURE_BUILD_DIR") or
                     Path(self.build_temp).resolve() / "cmake").resolve()
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCULTURE_PYTHON=ON",
                     f"-DPython_EXECUTABLE={sys.executable}"]
        if not (build / "CMakeCache.txt").exists():
            configure.append("-DCMAKE_BUILD_TYPE=Release")
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
        subprocess.check_call(configure)
        # As many jobs as the CPUs this process may run on (what `nproc` says; os.cpu_count()
        # counts the machine's, which a container or taskset may not give it).
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(len(os.sched_getaffinity(0))))
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_culture", "-j", jobs])
        built = next((build / "python" / "culture").glob("_culture*.so"))
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


class BuildPyWithStdlib(build_py):
    def run(self) -> None:
        super().run()
        shutil.copytree(ROOT / "stdlib", Path(self.build_lib) / "culture" / "stdlib",
                        dirs_exist_ok=True)
        # The simulator's shipped scenarios (culture sim --scenario NAME).
        shutil.copytree(ROOT / "sim" / "scenarios", Path(self.build_lib) / "culture" / "scenarios",
                        dirs_exist_ok=True)


setup(
    version=project_version(),
    packages=["culture"],
    package_dir={"culture": "python/culture"},
    package_data={"culture": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("culture._culture", sources=[])],
    cmdclass={"build_ext": CMakeBuild, "build_py": BuildPyWithStdlib},
    options={"build": {"build_base": "build/pip"}},
    zip_safe=False,
)

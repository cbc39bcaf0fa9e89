"""pip's entry to the Python module: builds `sharplines._sharplines` with the project's CMake
(the target sharplines_python, nothing else: no tests, benchmarks, STEP plugin or viewer) for
the interpreter running pip, and packages it with python/sharplines/__init__.py.
SHARPLINES_CMAKE_ARGS adds configure options; ccache is used when present."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(self.build_temp).resolve() / "cmake"
        args = ["-DCMAKE_BUILD_TYPE=Release", "-DSHARPLINES_PYTHON=ON", "-DSHARPLINES_TESTS=OFF",
                "-DSHARPLINES_BENCH=OFF", "-DSHARPLINES_STEP=OFF", f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        args += os.environ.get("SHARPLINES_CMAKE_ARGS", "").split()
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *args], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "sharplines_python", "-j", str(os.cpu_count() or 1)],
                       check=True)
        built = next((build / "python" / "sharplines").glob("_sharplines*.so"))
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(packages=["sharplines"], package_dir={"": "python"},
      ext_modules=[Extension("sharplines._sharplines", sources=[])], cmdclass={"build_ext": CMakeBuild})

"""Build of the neatbiped extension: SWIG generates the wrapper from bindings/swig/neatbiped.i and
bindings/python/neatbiped_python.i, and the extension links the library of the source tree.

The extension links the STATIC library (build/lib/libneatbiped.a, compiled with -fPIC) so the
installed package does not depend on the build tree or on LD_LIBRARY_PATH/rpath; Bullet and cJSON
come from the system's shared libraries (pkg-config bullet-float64 libcjson).

Environment: NB_ROOT (the source tree; default ../..), NB_BUILD (its build folder; default
$NB_ROOT/build). The library is built with `make lib` when it is missing."""
import os
import shlex
import subprocess

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.environ.get("NB_ROOT", os.path.join(HERE, "..", "..")))
BUILD = os.path.abspath(os.environ.get("NB_BUILD", os.path.join(ROOT, "build")))
STATIC = os.path.join(BUILD, "lib", "libneatbiped.a")


def pkg_config(*args):
    out = subprocess.check_output(["pkg-config"] + list(args), text=True)
    return shlex.split(out)


class BuildExt(build_ext):
    """Runs SWIG (wrapper into build_temp, the proxy module next to the package) and links the
    tree's static library."""

    def run(self):
        if not os.path.exists(STATIC):
            subprocess.check_call(["make", "-C", ROOT, "-j2", "BUILD=" + BUILD, "lib"])
        import numpy

        os.makedirs(self.build_temp, exist_ok=True)
        pkg_dir = os.path.join(HERE, "neatbiped") if self.inplace else os.path.join(self.build_lib, "neatbiped")
        os.makedirs(pkg_dir, exist_ok=True)
        wrap = os.path.join(self.build_temp, "neatbiped_wrap.c")
        subprocess.check_call([
            "swig", "-python", "-doxygen", "-Wall",
            "-I" + os.path.join(ROOT, "bindings", "swig"), "-I" + HERE, "-I" + os.path.join(ROOT, "include"),
            "-outdir", pkg_dir, "-o", wrap, os.path.join(HERE, "neatbiped_python.i"),
        ])
        for ext in self.extensions:
            ext.sources = [wrap]
            ext.include_dirs += [os.path.join(ROOT, "include"), numpy.get_include()]
            ext.extra_objects = [STATIC]
            ext.extra_link_args = pkg_config("--libs", "bullet-float64", "libcjson") + ["-lstdc++", "-lm", "-pthread"]
            ext.extra_compile_args = ["-fvisibility=hidden", "-Wno-unused-function", "-Wno-missing-field-initializers"]
            ext.depends = [STATIC]
        super().run()


setup(
    ext_modules=[Extension("neatbiped._core", sources=["neatbiped_python.i"])],
    cmdclass={"build_ext": BuildExt},
)

"""Bundles the C runtime into the package when one is at hand at install time.

The library copied next to isoquad/__init__.py is, in this order: $ISOQUAD_LIBRARY (a path to
libisoquad_runtime.so), or the checkout's build tree (../build/runtime/). Without either the
package installs alone and finds the library when imported (isoquad/_library.py). A wheel
with a bundled library is tagged for this platform, not "any".
"""
import os
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
LIBRARY = "libisoquad_runtime.so"


def runtime_library():
    """The library to bundle, or None."""
    env = os.environ.get("ISOQUAD_LIBRARY")
    if env:
        if not os.path.isfile(env):
            raise SystemExit("ISOQUAD_LIBRARY=%s: no such file (a path to %s)" % (env, LIBRARY))
        return env
    tree = os.path.join(HERE, "..", "build", "runtime", LIBRARY)
    return tree if os.path.isfile(tree) else None


class BuildWithRuntime(build_py):
    def run(self):
        super().run()
        lib = runtime_library()
        if lib is None:
            print("isoquad: no runtime library to bundle (set ISOQUAD_LIBRARY or build ../build); "
                  "the package will look for it when imported")
            return
        target = os.path.join(self.build_lib, "isoquad", LIBRARY)
        shutil.copyfile(os.path.realpath(lib), target)  # the file, not a symlink to it
        print("isoquad: bundled %s" % os.path.realpath(lib))


class PlatformDistribution(Distribution):
    def has_ext_modules(self):
        return runtime_library() is not None


setup(cmdclass={"build_py": BuildWithRuntime}, distclass=PlatformDistribution)

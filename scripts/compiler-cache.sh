# Sourced by scripts/build and scripts/test: a compiler cache, when ccache is
# installed (scripts/setup installs it). Sets `compiler_cache` to the CMake
# options that use it (empty without ccache, or with CCACHE_DISABLE=1).
#
# Why: CI builds a clean clone of the repository, the normal build and the
# sanitizer build; with the cache, every file that did not change since the
# last build on this machine (in any clone) is a cache hit instead of a
# compilation. The cache is ccache's own (~/.cache/ccache unless CCACHE_DIR
# says otherwise). Paths under the checkout are rewritten relative to the
# build folder (CCACHE_BASEDIR) and the build folder is not hashed
# (CCACHE_NOHASHDIR), so two clones share their entries; the debug
# information of a hit names the folder of the build that compiled it.
compiler_cache=()
if command -v ccache > /dev/null 2>&1 && [ "${CCACHE_DISABLE:-0}" != 1 ]; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
  export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
  # Both builds with debug information: 5 GB (ccache's default) keeps
  # one of them.
  export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-20G}
  compiler_cache=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

#!/usr/bin/env bash
# rad as a CMake package: `cmake --install` of the build into a scratch prefix, then a project
# outside rad (tests/package/) does find_package(rad), links rad::controller and rad::sim, and
# runs one dressing trial to completion from the installed models; the installed rad program,
# moved to another prefix, replays the paper from the data installed beside it.
# usage: cmake_package.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/../package" && pwd)
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"  # its first argument, here the build folder, as an absolute path in $rad
build=$rad

cmake --install "$build" --prefix "$PWD/prefix" >install.txt 2>&1 || { cat install.txt; fail "cmake --install"; }
for f in lib/cmake/rad/radConfig.cmake lib/cmake/rad/radConfigVersion.cmake lib/librad_controller.a \
         lib/librad_sim.a include/rad/controller/dressing_controller.h \
         include/rad/sim/sim_backend.h share/rad/models/scene/sim.yaml bin/rad; do
  test -e "prefix/$f" || fail "not installed: $f"
done

# The same sanitizer flags as the libraries, when they carry them.
flags=()
if grep -q '^RAD_SANITIZE:BOOL=ON' "$build/CMakeCache.txt"; then
  flags=(-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
cmake -S "$source_dir" -B user -DCMAKE_PREFIX_PATH="$PWD/prefix" -DCMAKE_BUILD_TYPE=Release \
  "${flags[@]}" >configure.txt 2>&1 || { cat configure.txt; fail "find_package(rad)"; }
cmake --build user >build.txt 2>&1 || { cat build.txt; fail "building against the package"; }
# The installed models, not the source tree's.
grep -q "share/rad/models" user/CMakeCache.txt user/CMakeFiles/dress.dir/flags.make ||
  fail "the project did not get rad_MODELS_DIR from the package"
user/dress >dress.txt 2>&1 || { cat dress.txt; fail "the trial did not complete"; }
grep -q "final state completed" dress.txt || fail "unexpected output: $(cat dress.txt)"
# An incompatible version is refused.
sed 's/find_package(rad 0.1 REQUIRED)/find_package(rad 9.0 REQUIRED)/' "$source_dir/CMakeLists.txt" >wrong.txt
mkdir -p wrong && cp wrong.txt wrong/CMakeLists.txt && cp "$source_dir/dress.cc" wrong/
if cmake -S wrong -B wrong/b -DCMAKE_PREFIX_PATH="$PWD/prefix" >wrong_out.txt 2>&1; then
  fail "find_package(rad 9.0) accepted the 0.1 package"
fi
grep -q "radConfigVersion.cmake\|version" wrong_out.txt || fail "no version message: $(cat wrong_out.txt)"

# The installed program, moved elsewhere, reads the data installed beside it.
mv prefix moved
code=0
moved/bin/rad paper --max-trials 1 --out paper --quiet >paper.txt 2>&1 || code=$?
{ [ "$code" = 0 ] || [ "$code" = 1 ]; } && test -s paper/comparison.md ||
  { cat paper.txt; fail "the installed rad paper (exit $code)"; }
rm moved/share/rad/reference/paper.yaml
code=0
moved/bin/rad paper --max-trials 1 --out paper2 --quiet >paper2.txt 2>&1 || code=$?
[ "$code" = 2 ] && grep -q "moved/share/rad/reference/paper.yaml" paper2.txt ||
  { cat paper2.txt; fail "without its installed reference (exit $code), rad paper should name it"; }
cat dress.txt
echo "cmake package: installed, found, linked and a trial run"

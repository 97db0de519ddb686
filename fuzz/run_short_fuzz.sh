#!/usr/bin/env bash
# A short libFuzzer run of the link decoder, part of the normal test suite (tests/link/CMakeLists.txt).
#   fuzz/run_short_fuzz.sh <source dir> <work dir> [seconds]
# Compiles fuzz/fuzz_frame_decoder.cpp and core/link/*.cpp with clang++ -fsanitize=fuzzer,address,undefined
# into <work dir>, copies the seed corpus there and fuzzes for [seconds] (default 15).
# Exit 77 (CTest: skipped) when no clang++ with libFuzzer is installed; non-zero on any finding.
set -euo pipefail
src=${1:?source dir}
work=${2:?work dir}
seconds=${3:-15}

cxx=""
for c in clang++ clang++-16 clang++-15 clang++-14; do
  if command -v "$c" >/dev/null 2>&1; then cxx=$c; break; fi
done
if [ -z "$cxx" ]; then
  echo "run_short_fuzz: no clang++ found, fuzz run skipped"
  exit 77
fi

mkdir -p "$work/corpus" "$work/artifacts"
bin="$work/fuzz_frame_decoder"
sources=("$src/fuzz/fuzz_frame_decoder.cpp" "$src"/core/link/*.cpp)
# Rebuild only when a source is newer than the binary.
rebuild=1
if [ -x "$bin" ]; then
  rebuild=0
  for s in "${sources[@]}" "$src"/core/link/*.hpp; do
    if [ "$s" -nt "$bin" ]; then rebuild=1; break; fi
  done
fi
if [ "$rebuild" = 1 ]; then
  echo "run_short_fuzz: compiling with $cxx"
  if ! "$cxx" -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
      -fno-sanitize-recover=undefined -I "$src/core" "${sources[@]}" -o "$bin.tmp" 2>"$work/compile.log"; then
    if grep -q "libclang_rt.fuzzer\|cannot find -l\|unsupported option" "$work/compile.log"; then
      echo "run_short_fuzz: $cxx has no libFuzzer runtime, fuzz run skipped"
      cat "$work/compile.log"
      exit 77
    fi
    cat "$work/compile.log"
    exit 1
  fi
  mv "$bin.tmp" "$bin"
fi
cp -n "$src"/fuzz/corpus/frame_decoder/* "$work/corpus/" 2>/dev/null || true
echo "run_short_fuzz: fuzzing for ${seconds} s"
exec "$bin" -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus"

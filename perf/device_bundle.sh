#!/usr/bin/env bash
# What perf/device_check.sh needs on a GPU machine, gathered here into .device/ (git-ignored;
# name it in the device tool's `carry`): the CUDA build's granmix, kernel tests and whole-scene
# timer (bash .ci/cuda first), the shared libraries they load from this Debian machine (the GPU
# machine runs another distribution: HDF5, toml++, Kokkos, CUDA 11.8's runtime and their
# dependencies travel; glibc stays, the newer one there runs programs linked against this
# one), and the settled paper bed of the timer's scene (settled here once by the CPU build's
# timer, bash .ci/build with perf/ on: the same paper.toml text, so the same cache key).
#   bash perf/device_bundle.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bundle=.device
exes=(build-cuda/apps/granmix build-cuda/tests/kernels/granmix_kernel_tests build-cuda/perf/granmix_bench_scene)
for exe in "${exes[@]}" build/perf/granmix_bench_scene; do
  [ -x "$exe" ] || { echo "device_bundle: $exe is missing (bash .ci/cuda; bash .ci/build)" >&2; exit 1; }
done
rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib" "$bundle/perf-cache"
cp "${exes[@]}" "$bundle/bin/"
for exe in "${exes[@]}"; do ldd "$exe"; done | awk '/=> \// {print $3}' | sort -u | while read -r lib; do
  case "$(basename "$lib")" in
    libc.so.* | libm.so.* | libdl.so.* | libpthread.so.* | librt.so.* | ld-linux*) ;;
    *) cp -L "$lib" "$bundle/lib/" ;;
  esac
done
build/perf/granmix_bench_scene --settle-only --cache-dir "$bundle/perf-cache" >/dev/null
size_kib=$(du -sk "$bundle" | cut -f1)
echo "device_bundle: $bundle/ holds $(ls "$bundle/bin" | wc -l) programs, $(ls "$bundle/lib" | wc -l) libraries, \
$(ls "$bundle/perf-cache" | wc -l) cached bed files: $((size_kib / 1024)) MiB (the device tool carries 64 MiB with the tree)"
if [ "$size_kib" -gt $((48 * 1024)) ]; then
  echo "device_bundle: over 48 MiB: with the working tree it may not travel" >&2
  exit 1
fi

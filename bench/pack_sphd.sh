#!/usr/bin/env bash
# Packs sphd with the shared libraries it needs (all but glibc's and the C++ runtime, which any
# newer Linux has) into build/gpu-dash.tar.xz, for a machine without this project's Debian
# packages (the GPU machine has no gRPC): unpacked in /tmp, /tmp/gpu-dash/run-sphd runs it.
#   bench/pack_sphd.sh [BUILD_DIR]      (default build/ci; the tarball is about 22 MB)
# On the other machine:
#   tar -xJf build/gpu-dash.tar.xz -C /tmp
#   python3 bench/dashboard_watchers.py --sphd /tmp/gpu-dash/run-sphd --device DEVICE_CUDA --daemon-cpus '' ...
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/ci}"
pack=build/gpu-dash
rm -rf "$pack" build/gpu-dash.tar.xz
mkdir -p "$pack/lib"
strip -o "$pack/sphd" "$build/server/sphd"
ldd "$build/server/sphd" | awk '$3 ~ /^\// {print $3}' \
  | grep -v -E '/(libc|libm|libdl|libpthread|librt|libstdc\+\+|libgcc_s)\.so' | xargs -I{} cp -L {} "$pack/lib/"
printf '#!/bin/sh\nLD_LIBRARY_PATH=/tmp/gpu-dash/lib exec /tmp/gpu-dash/sphd "$@"\n' > "$pack/run-sphd"
chmod +x "$pack/run-sphd"
tar -cJf build/gpu-dash.tar.xz -C build gpu-dash
echo "packed: build/gpu-dash.tar.xz ($(du -h build/gpu-dash.tar.xz | cut -f1)), $(ls "$pack/lib" | wc -l) libraries"

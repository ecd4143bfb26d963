# Sourced by the GPU-side scripts: unpacks the carried pack SPH_BINS_TAR (default
# build/gpu_bins.tar.xz, bench/pack_gpu_binaries.sh) once per pack into $bins and puts its lib/
# on the library path.
tarball="${SPH_BINS_TAR:-build/gpu_bins.tar.xz}"
bins="/tmp/sph_bins_$(basename "$tarball" .tar.xz)"
if [ ! -x "$bins/sph_gpu_tests" ]; then mkdir -p "$bins" && tar xJf "$tarball" -C "$bins"; fi
export LD_LIBRARY_PATH="$bins/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

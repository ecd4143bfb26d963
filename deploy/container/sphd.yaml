# sphd's settings inside the container image (deploy/container/build-image). Any of them can be
# set from the environment instead (SPHD_DATA_DIR, SPHD_GPUS, ...; docs/operations.md), and a
# file mounted over this one replaces them all.
listen: 0.0.0.0:50051
http_listen: 0.0.0.0:8080
data_dir: /var/lib/sphd
# No token here: give one with -e SPHD_TOKEN=... (or mount a token_file). sphd refuses to serve
# a non-loopback address without one unless insecure: true.

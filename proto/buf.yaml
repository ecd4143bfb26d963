# `buf lint` (tests/run runs it; buf comes from npm, tools/package.json). The sph.v1 contract
# keeps to buf's STANDARD rules: enum values prefixed with their enum's name and a zero value
# *_UNSPECIFIED, one request and one response message per call, services named *Service.
version: v2
lint:
  use:
    - STANDARD
  ignore:
    # Copies of upstream contracts, kept name for name: their names are what every gRPC
    # client already speaks (grpc.health.v1.Health, google.rpc.Status), not ours to change.
    - google/rpc
    - grpc/health

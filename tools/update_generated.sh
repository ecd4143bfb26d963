#!/usr/bin/env bash
# Rewrites the committed copies of what proto/sph/v1/case.proto declares (the case schema, the
# engine's defaults, the field reference) from the proto, after a field or its rule changed:
#   tools/update_generated.sh [BUILD_DIR]     (default build/ci; configured already)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/ci}"
cmake --build "$build" --target case_declarations
gen="$build/caselib/generated"
cp "$gen/case.schema.json" caselib/schema/case.schema.json
cp "$gen/case_defaults.hpp" core/include/sph/model/case_defaults.hpp
cp "$gen/case-fields.md" docs/case-fields.md
git status --short caselib/schema/case.schema.json core/include/sph/model/case_defaults.hpp docs/case-fields.md

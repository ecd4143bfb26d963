#!/usr/bin/env bash
# `cmake --install` into a fresh prefix puts every file where it goes: the binaries, their man
# pages, the bash completion, the systemd unit, the settings example, the Python package; the
# installed sphctl and sphd answer --version, the completion completes, the package imports.
#   install_layout.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "install_layout: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$work/usr" > "$work/install.log"
for f in bin/sphctl bin/sphd share/man/man1/sphctl.1 share/man/man8/sphd.8 \
         share/bash-completion/completions/sphctl lib/systemd/system/sphd.service \
         share/doc/sph/examples/sphd.yaml lib/python3/dist-packages/sph/__init__.py \
         lib/python3/dist-packages/sph/v1/service_pb2_grpc.py share/sph/case.schema.json; do
  [ -e "$work/usr/$f" ] || fail "$f is not installed"
done
"$work/usr/bin/sphctl" --version | grep -q '^sphctl [0-9.]* (commit ' || fail "sphctl --version"
"$work/usr/bin/sphd" --version | grep -q '^sphd [0-9.]* (commit ' || fail "sphd --version"
grep -q "submit" "$work/usr/share/man/man1/sphctl.1" || fail "the man page lacks the commands"
got=$(bash -c "source '$work/usr/share/bash-completion/completions/sphctl'; COMP_WORDS=(sphctl sub); COMP_CWORD=1; _sphctl; echo \${COMPREPLY[*]}")
[ "$got" = "submit" ] || fail "completion of 'sphctl sub' gave '$got'"
got=$(bash -c "source '$work/usr/share/bash-completion/completions/sphctl'; COMP_WORDS=(sphctl run --dev); COMP_CWORD=2; _sphctl; echo \${COMPREPLY[*]}")
[ "$got" = "--device" ] || fail "completion of 'sphctl run --dev' gave '$got'"
PYTHONPATH="$work/usr/lib/python3/dist-packages" /usr/bin/python3 -c "import sph; sph.load_case({'name': 'x'})" \
  || fail "the installed Python package does not import"
echo "install_layout: every file in place"

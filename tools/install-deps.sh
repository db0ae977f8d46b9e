#!/usr/bin/env bash
# Installs the Debian packages sphflume needs, only those missing; silent when all present.
#   tools/install-deps.sh          build, run and test dependencies
#   tools/install-deps.sh report   also the TeX packages for `make report`
#   tools/install-deps.sh fuzz     also clang and its libFuzzer runtime for `make fuzz`
set -euo pipefail
pkgs=(build-essential cmake pkg-config
      libeigen3-dev libgsl-dev libboost-test-dev libboost-iostreams-dev
      libboost-filesystem-dev libboost-system-dev libgnuplot-iostream-dev gnuplot-nox
      libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
      slurmctld slurmd slurm-client munge)  # the Slurm backend's test cluster (tools/slurm-local.sh)
if [ "${1:-}" = "fuzz" ]; then
  pkgs+=(clang libclang-rt-14-dev)
fi
if [ "${1:-}" = "report" ]; then
  pkgs+=(latexmk texlive-latex-base texlive-latex-recommended texlive-latex-extra
         texlive-fonts-recommended lmodern poppler-utils)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/usr/bin/env bash
# The main job: set-up, then the paper's scenario suite (moto paper, docs/paper_suite.md) into
# results/paper: report.md, per-scenario truth, estimates, metrics.json and figures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p results
./build/bin/moto paper --out results/paper
echo "report: results/paper/report.md"

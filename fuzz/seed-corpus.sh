#!/usr/bin/env bash
# Fills fuzz/corpus/<target>/ with the project's own bundled files as seeds.
set -euo pipefail
cd "$(dirname "$0")"
mkdir -p corpus/pipeline corpus/vgdl_game corpus/vgdl_level corpus/ptsp_map corpus/experiment
cp ../configs/agents/*.toml corpus/pipeline/
cp ../configs/experiments/*.toml corpus/experiment/ 2>/dev/null || true
for f in ../domains/vgdl/games/*.txt; do
    case "$f" in
        *_lvl*) cp "$f" corpus/vgdl_level/ ;;
        *) cp "$f" corpus/vgdl_game/ ;;
    esac
done
cp ../domains/ptsp/maps/* corpus/ptsp_map/ 2>/dev/null || true
echo "seeded: $(ls corpus/* | wc -l) files"

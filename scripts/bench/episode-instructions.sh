#!/bin/bash
# Instructions per forward-model call over whole agent episodes, under callgrind: the workload a study
# plays (an agent's decisions of 900 calls from the states its own episode reaches), counted exactly, so
# that two engines can be compared on a noisy machine (benches/README.md, issue #16's sixth session).
#
#   scripts/bench/episode-instructions.sh ./target/release/rhea chase lemmings chopper
#
# Prints `GAME INSTRUCTIONS_PER_CALL ticks=T` per game: one episode of AGENT (a-vanilla) with seed SEED (1)
# on level 0, its whole run (parsing and agent included) divided by its forward-model calls. Needs valgrind
# and the games (RHEA_GVGAI_DIR, or the bundled ones).
set -euo pipefail
if (( $# < 2 )); then
    echo "usage: $0 RHEA_BINARY GAME..." >&2
    exit 2
fi
RHEA="$1"
shift
AGENT="${AGENT:-a-vanilla}" SEED="${SEED:-1}"
for game in "$@"; do
    out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null \
        "$RHEA" play --agent "$AGENT" --game "$game" --seed "$SEED" 2>&1) || true
    instructions=$(grep -o "Collected : [0-9]*" <<<"$out" | grep -o "[0-9]*$") || true
    calls=$(grep -o "fm_calls=[0-9]*" <<<"$out" | grep -o "[0-9]*$") || true
    ticks=$(grep -o "ticks=[0-9]*" <<<"$out" | head -1) || true
    if [[ -z "$instructions" || -z "$calls" || "$calls" == 0 ]]; then
        echo "$game: no result from $RHEA (is valgrind installed, is the game found?):" >&2
        grep -v "^==" <<<"$out" >&2 || true
        exit 1
    fi
    echo "$game $((instructions / calls)) $ticks"
done

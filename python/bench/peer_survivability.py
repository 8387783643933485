"""NumPy peer of DTES's survivability Monte Carlo (issue #24 item 5; MODEL.md §9, accumulating-cut model): the
baseline of BM_MonteCarloBaseline1e6 — μ = 200 expected cuts per strand over the mission, n = 40 000 knots
(S = n + 1 equal segments), m = 2 strands, 10⁶ trials — vectorised over blocks of trials, timed beside DTES's
benchmark (one thread) by scripts/bench-peer.

Per trial: k_j ~ Poisson(μ) cuts on strand j, each in a uniform segment at a uniform time in the mission; a segment
is severed when both strands are cut in it, at the later of the two strands' first cuts there; the tether at the
first severed segment. Survival fraction against the closed form P = [1 − (1 − e^(−μ/S))²]^S; the severing times
are tallied (as DTES's 51 fractions) into a histogram.

    /usr/bin/python3 python/bench/peer_survivability.py [--trials 1000000] [--block 20000]
prints one JSON line.
"""
import argparse
import json
import math
import time

import numpy as np

MU, KNOTS, STRANDS = 200.0, 40000, 2


def first_cuts(key, t):
    """The first cut (earliest time) of each distinct key: sorted keys and their times."""
    order = np.lexsort((t, key))
    key, t = key[order], t[order]
    first = np.ones(key.size, dtype=bool)
    first[1:] = key[1:] != key[:-1]
    return key[first], t[first]


def block(rng, n, S):
    """Severing time of each of n trials (> 1: survived the mission)."""
    keys, times = [], []
    for _ in range(STRANDS):
        k = rng.poisson(MU, n)
        trial = np.repeat(np.arange(n, dtype=np.int64), k)
        keys.append(trial * S + rng.integers(0, S, trial.size, dtype=np.int64))
        times.append(rng.random(trial.size))
    # Only segments cut on both strands matter (≈ μ²/S per trial): select them before sorting by time.
    both2 = np.isin(keys[1], keys[0])
    both1 = np.isin(keys[0], keys[1][both2])
    k1, t1 = first_cuts(keys[0][both1], times[0][both1])
    k2, t2 = first_cuts(keys[1][both2], times[1][both2])
    seg_time = np.maximum(t1, t2)  # the same sorted distinct keys on both strands
    severed_at = np.full(n, 2.0)
    np.minimum.at(severed_at, k1 // S, seg_time)
    return severed_at


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=1000000)
    ap.add_argument("--block", type=int, default=20000)
    a = ap.parse_args()
    S = KNOTS + 1
    rng = np.random.default_rng(12345)
    s, c = time.perf_counter(), time.process_time()
    survivors = 0
    hist = np.zeros(51, dtype=np.int64)
    done = 0
    while done < a.trials:
        n = min(a.block, a.trials - done)
        sev = block(rng, n, S)
        survivors += int(np.count_nonzero(sev > 1.0))
        hist += np.histogram(sev[sev <= 1.0], bins=np.linspace(0, 1, 52))[0]
        done += n
    wall, cpu = time.perf_counter() - s, time.process_time() - c
    closed = (1 - (1 - math.exp(-MU / S)) ** 2) ** S
    print(json.dumps({"trials": a.trials, "survival": survivors / a.trials, "closed_form": closed,
                      "wall_s": wall, "cpu_s": cpu}))


if __name__ == "__main__":
    main()

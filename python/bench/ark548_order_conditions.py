"""Order conditions of the ARK5(4)8L[2]SA tableau in tests/bench/axial_imex.hpp (issue #24 item 2's IMEX lever).

An additive Runge–Kutta pair (explicit A_E, implicit A_I, one b) has order p when b·Φ(t) = 1/γ(t) for every rooted
tree t of up to p nodes with every colouring of its non-root nodes by E or I (Φ: the elementary weights, each
child's factor A_E or A_I by its colour); the embedding d to order p − 1. Reads the coefficients from the header, as
the prototype compiles them, and prints the largest residual of each.

    /usr/bin/python3 python/bench/ark548_order_conditions.py      (exit 1 if a condition fails by > 1e-12)
"""
import itertools
import pathlib
import re
import sys

import numpy as np

HEADER = pathlib.Path(__file__).resolve().parents[2] / "tests" / "bench" / "axial_imex.hpp"


def rational(text):
    a, _, b = text.partition("/")
    return float(a) / float(b) if b else float(a)


def tableau(src):
    mats = {"E": np.zeros((8, 8)), "I": np.zeros((8, 8))}
    for m in re.finditer(r"\b([EI])\[(\d)\]\[(\d)\] = (-?[\d.]+ / [\d.]+|-?[\d.]+);", src):
        mats[m.group(1)][int(m.group(2)), int(m.group(3))] = rational(m.group(4).replace(" ", ""))
    vec = {}
    for name in ("b", "d", "c"):
        body = re.search(r"k\." + name + r" = \{([^}]*)\}", src, re.S).group(1)
        vec[name] = np.array([rational(t.strip().replace(" ", "")) for t in body.split(",")])
    gamma = rational(re.search(r"gamma = ([\d.]+ / [\d.]+);", src).group(1).replace(" ", ""))
    ai = mats["I"]
    ai[7, :7] = vec["b"][:7]  # stiffly accurate: the last row is b (the header fills it so)
    for i in range(1, 8):
        ai[i, i] = gamma
    return mats["E"], ai, vec["b"], vec["d"], vec["c"]


def trees(n):
    """Rooted trees with n nodes, each a sorted tuple of its children."""
    if n == 1:
        return [()]
    out = set()

    def forests(rem, smallest):
        if rem == 0:
            yield ()
            return
        for k in range(1, rem + 1):
            for t in trees(k):
                if smallest is not None and (k, t) < smallest:
                    continue
                for rest in forests(rem - k, (k, t)):
                    yield (t,) + rest

    for f in forests(n - 1, None):
        out.add(tuple(sorted(f)))
    return sorted(out)


def size(t):
    return 1 + sum(size(c) for c in t)


def density(t):
    r = size(t)
    for c in t:
        r *= density(c)
    return r


def weights(t, colours, mats):
    v = np.ones(8)
    for child in t:
        v = v * (mats[next(colours)] @ weights(child, colours, mats))
    return v


def worst_residual(b, order, mats):
    worst = 0.0
    for n in range(1, order + 1):
        for t in trees(n):
            for cols in itertools.product((0, 1), repeat=size(t) - 1):
                worst = max(worst, abs(b @ weights(t, iter(cols), mats) - 1.0 / density(t)))
    return worst


def main():
    ae, ai, b, d, c = tableau(HEADER.read_text())
    rows = max(abs(ae.sum(1) - c).max(), abs(ai.sum(1) - c).max())
    main_res = worst_residual(b, 5, (ae, ai))
    emb_res = worst_residual(d, 4, (ae, ai))
    print(f"row sums {rows:.1e}, order 5 (all colourings) {main_res:.1e}, embedding order 4 {emb_res:.1e}")
    sys.exit(0 if max(rows, main_res, emb_res) < 1e-12 else 1)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Writes config/default_adult.yaml and config/default_adult.fll: the default rule base for an
average adult (design procedure in pdr_fuzzy/README.md, "The default base").

Reference relation the base encodes (no data fitted):
  * A waist IMU's dynamic acceleration over a step is close to a sinusoid at the step frequency,
    so the mean of | |f| - g | is p2p / pi and the strength S = p2p / (pi f)  [m/s];
    hence p2p ~= pi f S.
  * Weinberg's relation L = K p2p^(1/4), with K set so that a 1.70 m adult at normal cadence
    (f = 1.85 Hz, p2p = 5 m/s^2) makes 0.415 * 1.70 = 0.706 m steps.
Each cell of the Figure-12 table is the output term nearest to L at the centres of its input
terms. Run from the package directory: python3 scripts/design_default_adult.py
"""
import math
import os

HEIGHT = 1.70          # [m] reference walker
L_NORMAL = 0.415 * HEIGHT
P2P_NORMAL = 5.0       # [m/s^2] waist vertical peak-to-peak at normal cadence
K = L_NORMAL / P2P_NORMAL ** 0.25


def reference_length(f, s):
    return K * (math.pi * f * s) ** 0.25


FREQ_RANGE = (0.5, 3.5)
FREQ = [("VERY_SLOW", 1.2), ("SLOW", 1.5), ("NORMAL", 1.8), ("FAST", 2.1), ("VERY_FAST", 2.4)]
STR_RANGE = (0.0, 4.0)
STR = [("VERY_WEAK", 0.3), ("WEAK", 0.6), ("MEDIUM", 0.9), ("STRONG", 1.2), ("VERY_STRONG", 1.5)]
LEN_RANGE = (0.1, 1.5)
LEN = [("VERY_SHORT", 0.35), ("SHORT", 0.45), ("RATHER_SHORT", 0.55), ("MEDIUM", 0.65),
       ("RATHER_LONG", 0.75), ("LONG", 0.85), ("VERY_LONG", 0.95)]
LEN_HALF_WIDTH = 0.10


def input_terms(terms, rng):
    """Ruspini partition: triangles through the neighbours' centres, shoulders to the bounds."""
    out = []
    for i, (name, c) in enumerate(terms):
        left = terms[i - 1][1] if i > 0 else None
        right = terms[i + 1][1] if i + 1 < len(terms) else None
        if left is None:
            out.append((name, "trapezoid", [rng[0], rng[0], c, right]))
        elif right is None:
            out.append((name, "trapezoid", [left, c, rng[1], rng[1]]))
        else:
            out.append((name, "triangle", [left, c, right]))
    return out


def table():
    rows = []
    for _, f in FREQ:
        row = []
        for _, s in STR:
            l = reference_length(f, s)
            row.append(min(LEN, key=lambda t: abs(t[1] - l))[0])
        rows.append(row)
    return rows


def num(x):
    return ("%.4f" % x).rstrip("0").rstrip(".") if x != 0 else "0"


def write_yaml(path, fterms, sterms, lterms, rows):
    w = lambda name, shape, p: "      - {name: %s, shape: %s, params: [%s]}\n" % (
        name, shape, ", ".join(num(v) for v in p))
    with open(path, "w") as o:
        o.write("# Default step-length rule base for an average adult (1.70 m), waist IMU.\n")
        o.write("# Written by scripts/design_default_adult.py; design: README.md, \"The default base\".\n")
        o.write("name: default_adult\n")
        o.write("description: >\n  Mamdani max-min base encoding L = %.4f (pi f S)^(1/4) m at the term\n"
                "  centres (Weinberg with p2p = pi f S; 0.415 h at normal cadence for h = 1.70 m).\n" % K)
        o.write("reference_height: %s  # [m] the estimator scales the output by height / 1.70\n" % num(HEIGHT))
        o.write("model_std: 0.05        # [m] per-step length error of an untuned base\n")
        o.write("inputs:\n")
        o.write("  frequency:  # step frequency = 1 / step period\n    unit: Hz\n")
        o.write("    range: [%s, %s]\n    terms:\n" % (num(FREQ_RANGE[0]), num(FREQ_RANGE[1])))
        for t in fterms: o.write(w(*t))
        o.write("  strength:  # integral over the step of | |specific force| - g |\n    unit: m/s\n")
        o.write("    range: [%s, %s]\n    terms:\n" % (num(STR_RANGE[0]), num(STR_RANGE[1])))
        for t in sterms: o.write(w(*t))
        o.write("output:\n  length:  # step length\n    unit: m\n")
        o.write("    range: [%s, %s]\n" % (num(LEN_RANGE[0]), num(LEN_RANGE[1])))
        o.write("    centroid_resolution: 10000  # used only if a term is gaussian\n    terms:\n")
        for t in lterms: o.write(w(*t))
        o.write("rules:  # Figure 12 layout: rows = frequency terms, columns = strength terms\n")
        o.write("  columns: [%s]\n  rows:\n" % ", ".join(n for n, _ in STR))
        width = max(len(n) for n, _ in FREQ)
        for (fname, _), row in zip(FREQ, rows):
            o.write("    %s [%s]\n" % ((fname + ":").ljust(width + 1), ", ".join(c.ljust(12) for c in row).rstrip()))


def write_fll(path, fterms, sterms, lterms, rows):
    fll_shape = {"triangle": "Triangle", "trapezoid": "Trapezoid"}
    def terms(o, ts):
        for name, shape, p in ts:
            o.write("  term: %s %s %s\n" % (name, fll_shape[shape], " ".join(num(v) for v in p)))
    with open(path, "w") as o:
        o.write("# The same base as default_adult.yaml in the fuzzylite language (FLL).\n")
        o.write("Engine: default_adult\n")
        for var, rng, ts in (("frequency", FREQ_RANGE, fterms), ("strength", STR_RANGE, sterms)):
            o.write("InputVariable: %s\n  enabled: true\n  range: %s %s\n  lock-range: false\n" % (var, num(rng[0]), num(rng[1])))
            terms(o, ts)
        o.write("OutputVariable: length\n  enabled: true\n  range: %s %s\n  lock-range: false\n" % (num(LEN_RANGE[0]), num(LEN_RANGE[1])))
        o.write("  aggregation: Maximum\n  defuzzifier: Centroid 10000\n  default: nan\n  lock-previous: false\n")
        terms(o, lterms)
        o.write("RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n"
                "  implication: Minimum\n  activation: General\n")
        for (fname, _), row in zip(FREQ, rows):
            for (sname, _), cell in zip(STR, row):
                o.write("  rule: if frequency is %s and strength is %s then length is %s\n" % (fname, sname, cell))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    cfg = os.path.join(here, "..", "config")
    fterms = input_terms(FREQ, FREQ_RANGE)
    sterms = input_terms(STR, STR_RANGE)
    lterms = [(n, "triangle", [c - LEN_HALF_WIDTH, c, c + LEN_HALF_WIDTH]) for n, c in LEN]
    rows = table()
    write_yaml(os.path.join(cfg, "default_adult.yaml"), fterms, sterms, lterms, rows)
    write_fll(os.path.join(cfg, "default_adult.fll"), fterms, sterms, lterms, rows)
    print("K = %.4f; reference lengths at the term centres [m]:" % K)
    for (fname, f), row in zip(FREQ, rows):
        print("  %-9s " % fname + " ".join("%.3f" % reference_length(f, s) for _, s in STR))


if __name__ == "__main__":
    main()

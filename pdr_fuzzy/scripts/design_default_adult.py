#!/usr/bin/env python3
"""Writes config/default_adult.yaml and config/default_adult.fll: the default rule base for an
average adult (design procedure in pdr_fuzzy/README.md, "The default base"). No data is fitted:
the relation comes from gait mechanics and published constants.

Reference relation the base encodes, the inverted pendulum of walking (Zijlstra & Hof 2003)
with its step-to-step transition (Donelan, Kram & Kuo 2002):
  * During single support the waist vaults over the stance leg of length l on an arc that spans
    L / K of the step L (K = 1.25, Zijlstra & Hof's published correction for the double-support
    part of the step); at the arc's ends the leg is at sin(theta) = L / (2 K l) from the vertical.
  * Leg length l = 0.53 x height (hip height, anthropometric average).
  * Moving at the walking speed v = L f, the waist's vertical velocity goes from +v sin(theta) to
    -v sin(theta) over the arc (centripetal acceleration, downward) and is turned back up at the
    transition to the next leg (upward): one lobe of each sign per step, each a velocity change of
    v L / (K l). The strength S (integral over the step of | |f| - g |, i.e. of the rectified
    vertical acceleration, the horizontal parts being of second order) is their sum:
        S = 2 v L / (K l) = 2 f L^2 / (K l),   so   L = sqrt(K l S / (2 f)).
  * The earlier design took the waist's vertical motion for a sinusoid at the step frequency
    (S = 4 pi f e for an excursion e) and put e into L = 2 K sqrt(2 l e - e^2). For the same
    excursion the pendulum's arc-and-transition acceleration has 4 K / pi = 1.59 times the
    sinusoid's strength (e = L^2 / (8 K^2 l), S = 16 K f e): the sinusoid read every strength as a
    too large excursion and gave too long steps.
The reference walker is 1.70 m tall; the estimator scales a base to another height by dynamic
similarity (frequency x sqrt(1.70 / h), strength x sqrt(h / 1.70), length x h / 1.70), under which
this relation holds for every height with l = 0.53 h.
Each cell of the Figure-12 table gets the output term (centres on a 2.5 cm grid, 5 cm half width)
nearest to L at the centres of its row and column terms. Run from anywhere: python3 scripts/design_default_adult.py
"""
import math
import os

HEIGHT = 1.70                 # [m] reference walker
LEG = 0.53 * HEIGHT           # [m] hip height
K = 1.25                      # Zijlstra & Hof (2003) correction factor


def reference_length(f, s):
    return math.sqrt(K * LEG * s / (2.0 * f))


FREQ_RANGE = (0.5, 3.5)
FREQ = [("VERY_SLOW", 1.0), ("SLOW", 1.3), ("RATHER_SLOW", 1.6), ("NORMAL", 1.9),
        ("FAST", 2.2), ("VERY_FAST", 2.6)]
STR_RANGE = (0.0, 5.0)
STR = [("FAINT", 0.15), ("VERY_WEAK", 0.3), ("WEAK", 0.5), ("RATHER_WEAK", 0.75), ("MEDIUM", 1.05),
       ("RATHER_STRONG", 1.4), ("STRONG", 1.8), ("VERY_STRONG", 2.3), ("EXTREME", 3.0)]
LEN_RANGE = (0.1, 1.6)
LEN_STEP = 0.025               # [m] spacing of the output terms' centres
LEN_HALF = 0.05               # [m] half width of the output terms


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


def output_grid():
    lo = LEN_RANGE[0] + LEN_HALF
    n = int(round((LEN_RANGE[1] - LEN_HALF - lo) / LEN_STEP)) + 1
    return [round(lo + i * LEN_STEP, 4) for i in range(n)]


def term_name(centre):
    return "L%04d" % int(round(1000 * centre))   # L0675: designed around 0.675 m


def table():
    grid = output_grid()
    rows = []
    for _, f in FREQ:
        rows.append([min(grid, key=lambda c: abs(c - reference_length(f, s))) for _, s in STR])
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
        o.write("description: >\n"
                "  Mamdani max-min base encoding the inverted pendulum with its step-to-step\n"
                "  transition, L = sqrt(K l S / (2 f)) (the strength S is twice the vertical\n"
                "  velocity change v L / (K l) of the arc), l = 0.53 x 1.70 m, K = %s\n"
                "  (Zijlstra and Hof 2003), at the term centres; output terms on a 2.5 cm grid.\n" % num(K))
        o.write("reference_height: %s  # [m] other heights: dynamic similarity (README)\n" % num(HEIGHT))
        o.write("model_std: 0.05        # [m] per-step length error of an untuned base\n")
        o.write("inputs:\n")
        o.write("  frequency:  # step frequency = 1 / step period\n    unit: Hz\n")
        o.write("    range: [%s, %s]\n    terms:\n" % (num(FREQ_RANGE[0]), num(FREQ_RANGE[1])))
        for t in fterms: o.write(w(*t))
        o.write("  strength:  # integral over the step of | |specific force| - g |\n    unit: m/s\n")
        o.write("    range: [%s, %s]\n    terms:\n" % (num(STR_RANGE[0]), num(STR_RANGE[1])))
        for t in sterms: o.write(w(*t))
        o.write("output:\n  length:  # step length; term LNNNN is designed around NNNN mm\n    unit: m\n")
        o.write("    range: [%s, %s]\n" % (num(LEN_RANGE[0]), num(LEN_RANGE[1])))
        o.write("    centroid_resolution: 10000  # used only if a term is gaussian\n    terms:\n")
        for t in lterms: o.write(w(*t))
        o.write("rules:  # Figure 12 layout: rows = frequency terms, columns = strength terms\n")
        o.write("  columns: [%s]\n  rows:\n" % ", ".join(n for n, _ in STR))
        width = max(len(n) for n, _ in FREQ)
        for (fname, _), row in zip(FREQ, rows):
            o.write("    %s [%s]\n" % ((fname + ":").ljust(width + 1), ", ".join(term_name(c) for c in row)))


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
                o.write("  rule: if frequency is %s and strength is %s then length is %s\n" % (fname, sname, term_name(cell)))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    cfg = os.path.join(here, "..", "config")
    fterms = input_terms(FREQ, FREQ_RANGE)
    sterms = input_terms(STR, STR_RANGE)
    rows = table()
    used = sorted({c for row in rows for c in row})
    lterms = [(term_name(c), "triangle", [c - LEN_HALF, c, c + LEN_HALF]) for c in used]
    write_yaml(os.path.join(cfg, "default_adult.yaml"), fterms, sterms, lterms, rows)
    write_fll(os.path.join(cfg, "default_adult.fll"), fterms, sterms, lterms, rows)
    print("reference lengths at the term centres [m] (rows: frequency, columns: strength):")
    for (fname, f), row in zip(FREQ, rows):
        print("  %-11s " % fname + " ".join("%.3f" % reference_length(f, s) for _, s in STR))


if __name__ == "__main__":
    main()

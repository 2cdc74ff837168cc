#!/usr/bin/env python3
"""Drying curve of examples/drying-bed (drying.txt of fix print): water left, mean grain
temperature, outlet vapour mass fraction, against the model's psychrometric limit (the
adiabatic saturation of the inlet air with the liquid of potentials/sdph_liquids.sdph).

    python3 plot_drying.py drying.txt out.png [T_in] [cp_g] [c_s] [interval]
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# water of potentials/sdph_liquids.sdph and air (the example's rho/g ideal molar mass)
ANTOINE = (10.196, 1730.63, -39.724)
M_V, M_AIR, H_FG, T_BP, P_ABS = 0.018015, 0.0289647, 2.257e6, 373.15, 101325.0


def saturation_mass_fraction(temp):
    a, b, c = ANTOINE
    x = 10 ** (a - b / (c + temp)) / P_ABS
    return x * M_V / (x * M_V + (1 - x) * M_AIR)


def adiabatic_saturation(t_in, cp_g, c_s):
    """T and Y where cp_g (T_in - T) = Y/(1-Y) L(T), L of Kirchhoff as fix fvm/gas uses it."""
    lo, hi = 250.0, t_in
    for _ in range(200):
        t = 0.5 * (lo + hi)
        y = saturation_mass_fraction(t)
        latent = H_FG + (cp_g - c_s) * (t - T_BP)
        if cp_g * (t_in - t) > y / (1 - y) * latent:
            lo = t
        else:
            hi = t
    return t, saturation_mass_fraction(t)


def main():
    name, out = sys.argv[1], sys.argv[2]
    t_in = float(sys.argv[3]) if len(sys.argv) > 3 else 393.15
    cp_g = float(sys.argv[4]) if len(sys.argv) > 4 else 1006.43
    c_s = float(sys.argv[5]) if len(sys.argv) > 5 else 840.0
    every = int(sys.argv[6]) if len(sys.argv) > 6 else 5
    rows = [list(map(float, line.split())) for line in open(name) if not line.startswith("#")]
    if len(rows) < 2 * every:
        sys.exit(f"{name}: only {len(rows)} lines")
    t_as, y_as = adiabatic_saturation(t_in, cp_g, c_s)
    t = [r[0] for r in rows]
    mid, y_out = [], []
    for a, b in zip(rows[::every], rows[every::every]):
        mid.append(0.5 * (a[0] + b[0]))
        y_out.append((b[6] - a[6]) / (b[7] - a[7]))
    # the drying period after the start-up: water left between 80 % and 30 % of the start
    # (before it the bed's own heat adds to the air's; after it dry groups take a share of the
    # heat): mean grain temperature, mean outlet Y and drying rate there
    span = [k for k, (a, b) in enumerate(zip(rows[::every], rows[every::every]))
            if 0.3 <= b[2] and a[2] <= 0.8]
    if span:
        first, last = rows[span[0] * every], rows[(span[-1] + 1) * every]
        ts_mean = sum(r[3] for r in rows[span[0] * every : (span[-1] + 1) * every + 1]) / (
            len(span) * every + 1)
        y_mean = (last[6] - first[6]) / (last[7] - first[7])
        rate = (first[1] - last[1]) / (last[0] - first[0])
        print(f"water 80-30 %: {first[0]:.2f}-{last[0]:.2f} s, drying rate {rate:.4e} kg/m/s, mean "
              f"grain temperature {ts_mean:.3f} K (T_as {t_as:.3f} K: {ts_mean - t_as:+.3f} K), "
              f"outlet Y {y_mean:.5f} (saturated at T_as {y_as:.5f}: ratio {y_mean / y_as:.3f})")
    print(f"last line {rows[-1][0]:.2f} s: water left {rows[-1][2]:.4f}, grains {rows[-1][3]:.3f} K, "
          f"mean gas {rows[-1][4]:.3f} K")
    fig, ax = plt.subplots(3, 1, figsize=(6, 7.5), sharex=True)
    ax[0].plot(t, [r[2] for r in rows], "k-")
    ax[0].set_ylabel("water left (fraction)")
    ax[1].plot(t, [r[3] for r in rows], "r-", label="mean grain temperature")
    ax[1].axhline(t_as, color="b", ls="--", label=f"adiabatic saturation {t_as:.2f} K")
    ax[1].set_ylabel("T (K)")
    ax[1].legend(fontsize=8)
    ax[2].plot(mid, y_out, "g.-", label="outlet (vapour out / gas out)")
    ax[2].axhline(y_as, color="b", ls="--", label=f"saturated at {t_as:.2f} K: {y_as:.4f}")
    ax[2].set_ylabel("vapour mass fraction")
    ax[2].set_xlabel("t after the switch to hot air (s)")
    ax[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"adiabatic saturation {t_as:.4f} K, Y {y_as:.5f}; {len(rows)} lines; wrote {out}")


if __name__ == "__main__":
    main()

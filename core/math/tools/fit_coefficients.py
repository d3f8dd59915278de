#!/usr/bin/env python3
"""Derive the polynomial coefficients used by core/math (run once, paste the output).

Each kernel is written as  f(x) = leading terms + x^k * g(t)  with t = x^2 (or x for exp), and g
is approximated on the reduced interval by mpmath.chebyfit (Chebyshev interpolation, close to
minimax), then rounded to float32 (IEEE round-to-nearest via struct). The printed error is the
fit error of g before float rounding; the C++ tests measure the end-to-end error in ulps.
Requires only mpmath.  Usage: python3 fit_coefficients.py
"""
import struct
import mpmath as mp

mp.mp.dps = 50


def f32(v):
    return struct.unpack('<f', struct.pack('<f', float(v)))[0]


def show(name, g, a, b, deg):
    coeffs, err = mp.chebyfit(g, [a, b], deg + 1, error=True)
    # chebyfit returns the highest degree first; print lowest first (Horner order documented there).
    lo_first = list(reversed(coeffs))
    print(f"{name}: interval [{mp.nstr(a, 8)}, {mp.nstr(b, 8)}] degree {deg} fit error {mp.nstr(err, 3)}")
    for i, c in enumerate(lo_first):
        print(f"  c{i} = {f32(c):.9e}f")


def small_t(g, series0):
    """g(t) with its series value at t==0 (avoid 0/0)."""
    return lambda t: series0 if t == 0 else g(t)


# sin(r) = r + r*t*S(t), t = r^2, |r| <= pi/4 + 2^-9 (slack for the rounded quadrant count)
show("sin S(t)", small_t(lambda t: (mp.sin(mp.sqrt(t)) / mp.sqrt(t) - 1) / t, mp.mpf(-1) / 6),
     mp.mpf(0), (mp.pi / 4 + mp.mpf(2) ** -9) ** 2, 3)
# cos(r) = 1 - t/2 + t*t*C(t)
show("cos C(t)", small_t(lambda t: (mp.cos(mp.sqrt(t)) - 1 + t / 2) / (t * t), mp.mpf(1) / 24),
     mp.mpf(0), (mp.pi / 4 + mp.mpf(2) ** -9) ** 2, 3)
# atan(w) = w + w*t*A(t), |w| <= tan(pi/8)
show("atan A(t)", small_t(lambda t: (mp.atan(mp.sqrt(t)) / mp.sqrt(t) - 1) / t, mp.mpf(-1) / 3),
     mp.mpf(0), mp.tan(mp.pi / 8) ** 2, 5)
# asin(x) = x + x*t*P(t), |x| <= 1/2
show("asin P(t)", small_t(lambda t: (mp.asin(mp.sqrt(t)) / mp.sqrt(t) - 1) / t, mp.mpf(1) / 6),
     mp.mpf(0), mp.mpf(1) / 4, 6)
# exp(r) = 1 + r + r*r*E(r), |r| <= ln2/2
show("exp E(r)", small_t(lambda r: (mp.exp(r) - 1 - r) / (r * r), mp.mpf(1) / 2),
     -mp.log(2) / 2, mp.log(2) / 2, 5)
# log(1+f) = 2s + s*z*L(z), s = f/(2+f), z = s^2, |s| <= (sqrt2-1)/(sqrt2+1)
smax = (mp.sqrt(2) - 1) / (mp.sqrt(2) + 1)
show("log L(z)", small_t(lambda z: (mp.log((1 + mp.sqrt(z)) / (1 - mp.sqrt(z))) - 2 * mp.sqrt(z)) / (mp.sqrt(z) * z),
                         mp.mpf(2) / 3), mp.mpf(0), smax ** 2, 3)
# tanh(x) = x + x*t*T(t), |x| <= 0.55
show("tanh T(t)", small_t(lambda t: (mp.tanh(mp.sqrt(t)) / mp.sqrt(t) - 1) / t, mp.mpf(-1) / 3),
     mp.mpf(0), mp.mpf('0.55') ** 2, 7)

#!/usr/bin/env python3
"""Derive the converted and CALIBRATED numbers of data/aircraft/*.txt.

Run from the repository root:   python3 tools/aircraft_calibrate.py

Every aircraft file states which of its numbers come from this script.  The
script does two things, both in closed form (no iteration):

1. Conversions of published data to the library's aerodynamic model (the
   form documented above ws_aero_coeffs in include/windshear.h):
   * EJ: the CR-2144 JetStar drag polar CD = CDp + K CL^2 (through the
     sea-level M 0.23 point; doc/aircraft.md, EJ) is
     expanded in alpha: CD = (CDp + K CL0^2) + 2 K CL0 CLa a + K CLa^2 a^2.
   * STOL: the UIUC Twin Otter body-axis CX(a), CZ(a) become stability-axis
     CL = -CZ cos a + CX sin a, CD = -CX cos a - CZ sin a, fitted by least
     squares over a = -4..14 deg with CL linear and CD quadratic in a.

2. Calibrations (CALIBRATED in the files).  For a steady straight glide at
   airspeed V, inertial = air-relative path angle gamma (still air), wings
   level and no sideslip, the trim equations of the built-in model
   (src/ws_aero.c; thrust T at incidence eps above body x, its line at
   body z = zT) are, in stability axes,
       D = T cos(a + eps) - m g sin(gamma)
       L = m g cos(gamma) - T sin(a + eps)
       qbar S c Cm + T cos(eps) zT = 0,
   so the Table 4.1 values (a, T, trim surface) fix the required CL, CD
   and Cm exactly.  One constant per coefficient (Delta CL0, Delta CD0,
   Cm0 or Delta Cm0) is then set so the model gives those values.

Density: sea-level standard, rho = 1.225 kg/m^3 (0.0023769 slug/ft^3); see
doc/aircraft.md "Density" for why.  g = 9.80665 m/s^2.
"""
import math

FT = 0.3048
LB = 0.45359237
LBF = 4.4482216152605
KT = 1852.0 / 3600.0
D2R = math.pi / 180.0
G = 9.80665
RHO = 1.225


def required_coeffs(W_lb, V_mps, S_ft2, c_ft, gamma_deg, alpha_deg, T_lbf,
                    eps_deg=0.0, zT_ft=0.0):
    """CL, CD, Cm needed for trim (SI internally)."""
    m = W_lb * LB
    S = S_ft2 * FT * FT
    c = c_ft * FT
    T = T_lbf * LBF
    a, gam, eps = alpha_deg * D2R, gamma_deg * D2R, eps_deg * D2R
    qS = 0.5 * RHO * V_mps ** 2 * S
    D = T * math.cos(a + eps) - m * G * math.sin(gam)
    L = m * G * math.cos(gam) - T * math.sin(a + eps)
    Cm = -T * math.cos(eps) * zT_ft * FT / (qS * c)
    return L / qS, D / qS, Cm


def lstsq(rows, rhs):
    """Tiny normal-equation least squares (no numpy needed)."""
    n = len(rows[0])
    A = [[sum(r[i] * r[j] for r in rows) for j in range(n)] for i in range(n)]
    b = [sum(r[i] * y for r, y in zip(rows, rhs)) for i in range(n)]
    for i in range(n):  # Gauss-Jordan
        p = A[i][i]
        for j in range(n):
            A[i][j] /= p
        b[i] /= p
        for k in range(n):
            if k != i:
                f = A[k][i]
                for j in range(n):
                    A[k][j] -= f * A[i][j]
                b[k] -= f * b[i]
    return b


def pa():
    print("== PA (B727-200, flaps 30, gear down), Table 4.1 target")
    V = 230.0 * FT      # appendix V0 (Table 4.1: 136 kt)
    CL, CD, Cm = required_coeffs(141000, V, 1560, 15, -3.0, 7.20, 13762,
                                 eps_deg=2.0, zT_ft=0.0)
    a, iT = 7.20 * D2R, -5.62 * D2R
    # Miele/Bulirsch landing polynomials (aircraft.md 1.2) + stabilizer GUESS
    C0, C1 = 0.7125, 6.087677
    B0, B1, B2 = 0.155233, 0.123691, 2.420265
    CLit, Cma, Cmit = 0.82, -1.2, -3.3
    dCL0 = CL - (C0 + C1 * a + CLit * iT)
    dCD0 = CD - (B0 + B1 * a + B2 * a * a)
    Cm0 = Cm - (Cma * a + Cmit * iT)
    print(f"   V = {V:.4f} m/s  required CL = {CL:.6f}  CD = {CD:.6f}  Cm = {Cm:.6f}")
    print(f"   CALIBRATED dCL0 = {dCL0:+.6f} -> CL0 = {C0 + dCL0:.6f}")
    print(f"   CALIBRATED dCD0 = {dCD0:+.6f} -> CD0 = {B0 + dCD0:.6f}")
    print(f"   CALIBRATED Cm0 = {Cm0:.6f}")
    print(f"   trim L/D = {CL / CD:.4f}")


def pa_takeoff():
    """Fig. 4.8 climb-out: theta 10 deg, gamma 6.4 deg (1800 fpm at 160 kt),
    thrust held at about 75 % of maximum (Ch. IV-3)."""
    print("== PA-TO (B727-200 takeoff), Fig. 4.8 climb-out target")
    V = 160.0 * KT
    gam = math.degrees(math.asin(1800.0 * FT / 60.0 / V))
    T = 0.75 * 44560.0
    a_deg = 10.0 - gam
    CL, CD, Cm = required_coeffs(169000, V, 1560, 15, gam, a_deg, T,
                                 eps_deg=2.0, zT_ft=0.0)
    a = a_deg * D2R
    # shapes of the Miele/Bulirsch landing set (aircraft.md 1.2); only the
    # constants are calibrated to the climb-out
    C0, C1 = 0.7125, 6.087677
    B0, B1, B2 = 0.155233, 0.123691, 2.420265
    # the stabilizer is not targeted: it is whatever trims the pitching
    # moment with the landing Cm0 (PA.txt), and its lift counts in CL
    CLit, Cma, Cmit, Cm0 = 0.82, -1.2, -3.3, -0.172892
    iT = (Cm - Cm0 - Cma * a) / Cmit
    dCL0 = CL - (C0 + C1 * a + CLit * iT)
    dCD0 = CD - (B0 + B1 * a + B2 * a * a)
    print(f"   V = {V:.4f} m/s  gamma = {gam:.4f} deg  alpha = {a_deg:.4f} deg  T = {T:.0f} lbf")
    print(f"   required CL = {CL:.6f}  CD = {CD:.6f}; stabilizer then {math.degrees(iT):.3f} deg")
    print(f"   CALIBRATED dCL0 = {dCL0:+.6f} -> CL0 = {C0 + dCL0:.6f}")
    print(f"   CALIBRATED dCD0 = {dCD0:+.6f} -> CD0 = {B0 + dCD0:.6f}")


def ej():
    print("== EJ (JetStar, flaps 50, gear down), Table 4.1 target")
    V = 248.0 * FT      # appendix V0 (Table 4.1: 147 kt)
    CL, CD, Cm = required_coeffs(37400, V, 542.5, 10.93, -2.96, 8.28, 5147,
                                 eps_deg=0.0, zT_ft=-1.98)
    a, iT = 8.28 * D2R, -6.20 * D2R
    # CR-2144 sea level M 0.23 (aircraft.md 2.1-2.2)
    CLref = 38205.0 / (78.4 * 542.5)
    aref = 11.2 * D2R
    CLa, CDref, CDa_ref = 5.19, 0.0775, 0.756
    CLde, Cma, Cmde = 0.398, -0.691, -0.818
    CLit, Cmit = 1.3 * CLde, 1.3 * Cmde          # GUESS
    K = CDa_ref / (2.0 * CLref * CLa)
    CDp = CDref - K * CLref ** 2
    CL0_clean = CLref - CLa * aref
    dCL0 = CL - (CL0_clean + CLa * a + CLit * iT)
    CL0 = CL0_clean + dCL0
    CLwb = CL0 + CLa * a                          # polar uses wing-body CL
    dCD0 = CD - (CDp + K * CLwb ** 2)
    Cm0 = Cm - (Cma * a + Cmit * iT)
    print(f"   V = {V:.4f} m/s  required CL = {CL:.6f}  CD = {CD:.6f}  Cm = {Cm:.6f}")
    print(f"   CR-2144 point CL = {CLref:.6f} at {math.degrees(aref):.1f} deg; clean CL0 = {CL0_clean:.6f}")
    print(f"   polar: K = {K:.6f}  CDp = {CDp:.6f};  CLit = {CLit:.4f}  Cmit = {Cmit:.4f}")
    print(f"   CALIBRATED dCL0 (flaps 50 + gear) = {dCL0:+.6f} -> CL0 = {CL0:.6f}")
    print(f"   CALIBRATED dCD0 (flaps 50 + gear) = {dCD0:+.6f}")
    CD0 = CDp + dCD0 + K * CL0 ** 2
    print(f"   alpha form: CD0 = {CD0:.6f}  CDa = {2 * K * CL0 * CLa:.6f}  CDa2 = {K * CLa * CLa:.6f}")
    print(f"   CALIBRATED Cm0 = {Cm0:.6f}")
    print(f"   trim L/D = {CL / CD:.4f}")


def stol():
    print("== STOL (DHC-6 Twin Otter, flaps 40), Table 4.1 target")
    V = 118.0 * FT      # appendix V0 (Table 4.1: 70 kt)
    CL, CD, Cm = required_coeffs(11000, V, 420, 6.5, -3.0, 5.61, 2343,
                                 eps_deg=0.0, zT_ft=0.0)
    a, de = 5.61 * D2R, -5.49 * D2R
    # UIUC clean set (aircraft.md 3.1), body axes
    rowsL, rhsL, rowsD, rhsD = [], [], [], []
    for i in range(0, 181):
        al = (-4.0 + 0.1 * i) * D2R
        CZ = -0.360 - 5.660 * al
        CX = -0.0488 + 0.223 * al + 1.659 * al * al
        rowsL.append([1.0, al])
        rhsL.append(-CZ * math.cos(al) + CX * math.sin(al))
        rowsD.append([1.0, al, al * al])
        rhsD.append(-CX * math.cos(al) - CZ * math.sin(al))
    L0, La = lstsq(rowsL, rhsL)
    D0, Da, Da2 = lstsq(rowsD, rhsD)
    errL = max(abs(L0 + La * r[1] - y) for r, y in zip(rowsL, rhsL))
    errD = max(abs(D0 + Da * r[1] + Da2 * r[1] ** 2 - y) for r, y in zip(rowsD, rhsD))
    CLde, Cma, Cmde, Cm0_clean = 0.608, -1.310, -1.740, 0.040
    print(f"   UIUC clean, stability axes fit over -4..14 deg: CL = {L0:.6f} + {La:.6f} a"
          f" (max err {errL:.5f});  CD = {D0:.6f} + {Da:.6f} a + {Da2:.6f} a^2 (max err {errD:.5f})")
    dCL0 = CL - (L0 + La * a + CLde * de)
    dCD0 = CD - (D0 + Da * a + Da2 * a * a)
    dCm0 = Cm - (Cm0_clean + Cma * a + Cmde * de)
    print(f"   V = {V:.4f} m/s  required CL = {CL:.6f}  CD = {CD:.6f}  Cm = {Cm:.6f}")
    print(f"   CALIBRATED dCL0 (flaps 40) = {dCL0:+.6f} -> CL0 = {L0 + dCL0:.6f}")
    print(f"   CALIBRATED dCD0 (flaps 40) = {dCD0:+.6f} -> CD0 = {D0 + dCD0:.6f}")
    print(f"   CALIBRATED dCm0 (flaps 40) = {dCm0:+.6f} -> Cm0 = {Cm0_clean + dCm0:.6f}")
    print(f"   trim L/D = {CL / CD:.4f}")


if __name__ == "__main__":
    pa()
    pa_takeoff()
    ej()
    stol()

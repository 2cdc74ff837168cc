#!/usr/bin/env python3
"""Independent 1-D checks of the k-epsilon channel of tests/unit/test_fvm_turbulence.cpp
(ChannelWallShearMatchesTheLogLaw): delta+ = 600, tau_w = rho g delta imposed; plain Python.

  solve(yf): the test's finite volumes across the half channel (faces yf, symmetry at the
            centre) with the same wall-cell treatment as sdph_fvm_kepsilon.cpp: tau_w from the
            log law of the first cell's centre velocity, P = tau_w u_tau/(kappa y_p),
            eps = C_mu^3/4 k^3/2/(kappa y_p); face mu_t linear in y (the arithmetic mean of the
            two cells on a uniform grid); interior P from central differences.
  ode(y0+): the model's equations above the wall-function point y0 on a fine grid, Dirichlet
            log-layer values (u of the log law, k = u_tau^2/sqrt(C_mu), eps = u_tau^3/(kappa y))
            at y0, the log law below: the grid-converged standard model with wall functions.
Results in doc/validation/turbulence.md.  Runs in about a minute.
"""
# the defaults of KEpsilonConstants; half channel delta = 1, nu = 1e-4, rho = 1, tau_w = u_tau^2
import math
kap, E, cmu, c1, c2, sk, se = 0.41, 9.8, 0.09, 1.44, 1.92, 1.0, 1.3
nu, delta, dplus = 1e-4, 1.0, 600.0
ut = dplus * nu / delta
g = ut * ut / delta

def wall_tau(U, y):
    # log law U/u = ln(E y u/nu)/kappa solved for u by Newton (y+ >= 11.2 assumed)
    u = ut
    for _ in range(100):
        f = u * math.log(E * y * u / nu) / kap - U
        df = (math.log(E * y * u / nu) + 1) / kap
        u -= f / df
    return u * u, u

def fm(v, yc, yf, i):
    # mu_t at the face between cells i and i+1, linear in y (the arithmetic mean on a uniform grid)
    t = (yf[i+1] - yc[i])/(yc[i+1] - yc[i])
    return (1-t)*v[i] + t*v[i+1]

def tdma(a, b, c, d):
    n = len(d); cp = [0.0]*n; dp = [0.0]*n
    cp[0] = c[0]/b[0]; dp[0] = d[0]/b[0]
    for i in range(1, n):
        m = b[i] - a[i]*cp[i-1]
        cp[i] = c[i]/m if i < n-1 else 0.0
        dp[i] = (d[i] - a[i]*dp[i-1])/m
    x = [0.0]*n; x[-1] = dp[-1]
    for i in range(n-2, -1, -1): x[i] = dp[i] - cp[i]*x[i+1]
    return x

def solve(yf, iters=20000, dt=2.0):
    N = len(yf) - 1
    yc = [0.5*(yf[i]+yf[i+1]) for i in range(N)]
    w = [yf[i+1]-yf[i] for i in range(N)]
    yp = yc[0]
    u = [ut*math.log(E*max(y,yp)*ut/nu)/kap for y in yc]
    k = [ut*ut/math.sqrt(cmu)]*N
    eps = [ut**3/(kap*max(y, yp)) for y in yc]
    prev = 0
    for it in range(iters):
        nut = [cmu*k[i]**2/eps[i] for i in range(N)]
        tau, us = wall_tau(u[0], yp)
        # momentum
        a=[0.0]*N; b=[0.0]*N; c=[0.0]*N; d=[0.0]*N
        for i in range(N):
            b[i] = w[i]/dt; d[i] = w[i]/dt*u[i] + g*w[i]
            if i > 0:
                D = (nu + fm(nut,yc,yf,i-1))/(yc[i]-yc[i-1]); a[i] -= D; b[i] += D
            else:
                b[i] += tau/u[0]    # wall viscosity form tau_w = mu_w u / y_p
            if i < N-1:
                D = (nu + fm(nut,yc,yf,i))/(yc[i+1]-yc[i]); c[i] -= D; b[i] += D
        u = tdma(a,b,c,d)
        tau, us = wall_tau(u[0], yp)
        # production
        P = [0.0]*N
        for i in range(1, N):
            up = u[i+1] if i < N-1 else u[i]
            yup = yc[i+1] if i < N-1 else 2*delta - yc[i]
            dudy = (up - u[i-1])/(yup - yc[i-1])
            P[i] = nut[i]*dudy*dudy
        P[0] = tau*us/(kap*yp)
        # k
        a=[0.0]*N; b=[0.0]*N; c=[0.0]*N; d=[0.0]*N
        for i in range(N):
            b[i] = w[i]/dt + w[i]*eps[i]/k[i]; d[i] = w[i]/dt*k[i] + w[i]*P[i]
            if i == 0:
                b[i] = w[i]/dt + w[i]*(cmu**0.75*math.sqrt(k[0])/(kap*yp))
            if i > 0:
                D = (nu + fm(nut,yc,yf,i-1)/sk)/(yc[i]-yc[i-1]); a[i] -= D; b[i] += D
            if i < N-1:
                D = (nu + fm(nut,yc,yf,i)/sk)/(yc[i+1]-yc[i]); c[i] -= D; b[i] += D
        k = tdma(a,b,c,d)
        # eps
        a=[0.0]*N; b=[0.0]*N; c=[0.0]*N; d=[0.0]*N
        for i in range(N):
            if i == 0:
                b[i] = 1.0; d[i] = cmu**0.75*k[0]**1.5/(kap*yp); continue
            b[i] = w[i]/dt + w[i]*c2*eps[i]/k[i]; d[i] = w[i]/dt*eps[i] + w[i]*c1*P[i]*eps[i]/k[i]
            D = (nu + fm(nut,yc,yf,i-1)/se)/(yc[i]-yc[i-1]); a[i] -= D; b[i] += D
            if i < N-1:
                D = (nu + fm(nut,yc,yf,i)/se)/(yc[i+1]-yc[i]); c[i] -= D; b[i] += D
        eps = tdma(a,b,c,d)
        bulk = sum(u[i]*w[i] for i in range(N))/delta
        if it > 100 and abs(bulk-prev) < 1e-12*bulk: break
        prev = bulk
    return yc, w, u, k, eps, it

def ode(y0p, M, dt=2.0, iters=40000):
    y0 = y0p*nu/ut; d = (delta - y0)/M
    y = [y0 + i*d for i in range(M+1)]
    u = [ut*math.log(E*yy*ut/nu)/kap for yy in y]
    k = [ut*ut/math.sqrt(cmu)]*(M+1)
    eps = [ut**3/(kap*yy) for yy in y]
    prev = 0
    for it in range(iters):
        nut = [cmu*k[i]**2/eps[i] for i in range(M+1)]
        def solvephi(phi, sig, src_p, src_d, fixed):
            a=[0.0]*(M+1); b=[0.0]*(M+1); c=[0.0]*(M+1); r=[0.0]*(M+1)
            b[0]=1.0; r[0]=fixed
            for i in range(1, M+1):
                wdt = d if i < M else d/2
                b[i] = wdt/dt + wdt*src_d[i]; r[i] = wdt/dt*phi[i] + wdt*src_p[i]
                D = (nu + 0.5*(nut[i]+nut[i-1])/sig)/d; a[i] -= D; b[i] += D
                if i < M:
                    D = (nu + 0.5*(nut[i]+nut[i+1])/sig)/d; c[i] -= D; b[i] += D
            return tdma(a,b,c,r)
        u = solvephi(u, 1.0, [g]*(M+1), [0.0]*(M+1), ut*math.log(E*y0p)/kap)
        P = [0.0]*(M+1)
        for i in range(1, M+1):
            dudy = (u[i+1]-u[i-1])/(2*d) if i < M else 0.0
            P[i] = nut[i]*dudy*dudy
        k = solvephi(k, sk, P, [eps[i]/k[i] for i in range(M+1)], ut*ut/math.sqrt(cmu))
        eps = solvephi(eps, se, [c1*P[i]*eps[i]/k[i] for i in range(M+1)],
                       [c2*eps[i]/k[i] for i in range(M+1)], ut**3/(kap*y0))
        bulk = sum(u[i]*(d if 0 < i < M else d/2) for i in range(M+1))
        if it > 100 and abs(bulk-prev) < 1e-12*bulk: break
        prev = bulk
    tau_top = (nu+0.5*(nut[0]+nut[1]))*(u[1]-u[0])/d
    below = y0*ut/kap*(math.log(E*y0p)-1)
    ubp = (bulk + below)/delta/ut
    tl = ut
    for _ in range(200): tl = ubp*ut*kap/(math.log(E*tl/nu)-1)
    print("ODE above y+ %.0f, %d intervals: U_b+ %.3f, U_c+ %.3f, tau at y0 / (tau_w (1 - y0/delta)) %.4f, tau_w / log law of U_b %.4f, %d iterations" %
          (y0p, M, ubp, u[-1]/ut, tau_top/(ut*ut*(1-y0/delta)), ut*ut/tl/tl, it))


def fv_report(name, yf):
    yc, w, u, k, eps, it = solve(yf)
    ubp = sum(u[i] * w[i] for i in range(len(w))) / delta / ut
    print("FV %s: %d cells, first centre y+ %.1f: U_b+ %.3f, U_c+ %.3f, tau_w / log law of U_b %.4f"
          % (name, len(w), yc[0] * ut / nu, ubp, u[-1] / ut, tau_ratio(ubp)))


def tau_ratio(ubp):
    # the test's reference: U_b/u = (ln(E delta u/nu) - 1)/kappa solved for u
    u = ut
    for _ in range(200):
        u = ubp * ut * kap / (math.log(E * delta * u / nu) - 1)
    return ut * ut / (u * u)


if __name__ == "__main__":
    for n in (10, 5):
        fv_report("uniform (the test's grid)", [i * delta / n for i in range(n + 1)])
    for h0 in (0.1, 0.2):
        for n in (36, 144):
            fv_report("wall cell %.1f + %d uniform" % (h0, n),
                      [0.0] + [h0 + (delta - h0) * i / n for i in range(n + 1)])
    for y0p in (30.0, 60.0):
        for m in (160, 640):
            ode(y0p, m)
    dean = (2 * (2 * dplus) ** 0.25 / 0.073) ** (1 / 1.75)
    print("references at delta+ %.0f: log law U_b+ %.3f, Dean C_f = 0.073 Re_b^-1/4 U_b+ %.3f"
          % (dplus, (math.log(E * dplus) - 1) / kap, dean))

"""Independent reference for the fix wear/siem tests: one sphere on the plane wall z = 0.

Integrates the contact law of docs/model.md eqs. 6-9 (Cundall & Strack linear spring-dashpot with a
Coulomb-limited tangential spring), i.e. what `fix wall/gran model hooke/stiffness tangential
history` implements, at a step much finer than the LIGGGHTS run, and accumulates the SIEM energy of
eq. 28 with the sign convention of docs/fix_wear_siem.md:
    F_ct = tangential contact force ON THE PARTICLE, v_t = tangential velocity of the particle's
    contact point relative to the wall, v = particle centre velocity relative to the wall,
    dE = -F_ct . v_t dt while F_ct . v_t < 0 and F_ct . v < 0.
Normal force F_n = k_n d + gamma_n m (-v_n) (d: overlap, v_n < 0 approaching; gamma_n per unit mass,
as hooke/stiffness without absolute_damping), no cut-off of the attractive damping tail (the
contact ends when the overlap returns to 0). Tangential: spring xi += v_t dt kept in the tangent
plane, F_t = -k_t xi - gamma_t m v_t, and if |k_t xi| > mu |F_n|: F_t = -mu |F_n| xi/|xi|,
xi = -F_t/k_t. Lever arm from the centre to the contact point: the undeformed radius R (the
overlaps in the tests are below 0.5 % of R). Symplectic Euler in time.

Nothing here is taken from erodem's code; it is the textbook law written out again.
"""
import math


def damping_per_mass(e, k, m):
    """gamma_n [1/s] such that a linear spring-dashpot contact of stiffness k, mass m rebounds with
    restitution e (damped oscillator, contact ends at zero overlap: Ting & Corkum 1992)."""
    ln_e = math.log(e)
    eta = -2.0 * ln_e * math.sqrt(m * k / (ln_e ** 2 + math.pi ** 2))  # [kg/s]
    return eta / m


def restitution(gamma_n, k, m):
    """Analytic restitution of the damped linear oscillator: exp(-pi zeta / sqrt(1 - zeta^2))."""
    zeta = gamma_n * m / (2.0 * math.sqrt(k * m))
    return math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta))


def _add(a, b):
    return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]


def _sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def _mul(s, a):
    return [s * a[0], s * a[1], s * a[2]]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def simulate(x0, v0, w0, radius, density, kn, kt, gamma_n, mu, t_end, h, gamma_t=0.0,
             gravity=0.0, t_start=0.0):
    """Sphere above the wall z = 0 (normal +z). Returns a dict with
    E_shear (eq. 28 with both conditions), E_slip_only (only F_t.v_t < 0 required),
    friction_work (-int F_t.v_t dt over all contact time, no condition), impacts (contacts that
    began), v, w, z at t_end, and max_overlap. Energies and impacts count only steps ending after
    t_start (a contact already under way at t_start is not an impact)."""
    mass = density * 4.0 / 3.0 * math.pi * radius ** 3
    inertia = 0.4 * mass * radius ** 2
    n = [0.0, 0.0, 1.0]
    lever = [0.0, 0.0, -radius]
    x, v, w = list(x0), list(v0), list(w0)
    xi = [0.0, 0.0, 0.0]
    e_shear = e_slip_only = friction_work = max_overlap = 0.0
    impacts = 0
    touching = False
    steps = int(round(t_end / h))
    for step in range(steps):
        counting = (step + 1) * h > t_start
        overlap = radius - x[2]
        force = [0.0, 0.0, -mass * gravity]
        torque = [0.0, 0.0, 0.0]
        if overlap > 0.0:
            if not touching and counting:
                impacts += 1
            touching = True
            max_overlap = max(max_overlap, overlap)
            v_contact = _add(v, _cross(w, lever))
            v_n = _dot(v_contact, n)
            v_t = _sub(v_contact, _mul(v_n, n))
            f_n = kn * overlap - gamma_n * mass * v_n
            xi = _add(xi, _mul(h, v_t))
            xi = _sub(xi, _mul(_dot(xi, n), n))
            spring = math.sqrt(_dot(xi, xi))
            if kt * spring > mu * abs(f_n):
                f_t = _mul(-mu * abs(f_n) / spring, xi)
                xi = _mul(-1.0 / kt, f_t)
            else:
                f_t = _sub(_mul(-kt, xi), _mul(gamma_t * mass, v_t))
            power = _dot(f_t, v_t) if counting else 0.0
            friction_work -= power * h
            if power < 0.0:
                e_slip_only -= power * h
                if _dot(f_t, v) < 0.0:
                    e_shear -= power * h
            force = _add(force, _add(_mul(f_n, n), f_t))
            torque = _cross(lever, f_t)
        else:
            touching = False
            xi = [0.0, 0.0, 0.0]
        v = _add(v, _mul(h / mass, force))
        w = _add(w, _mul(h / inertia, torque))
        x = _add(x, _mul(h, v))
    return {"E_shear": e_shear, "E_slip_only": e_slip_only, "friction_work": friction_work,
            "impacts": impacts, "v": v,
            "w": w, "z": x[2], "max_overlap": max_overlap, "mass": mass}


def simulate_planes(x0, v0, w0, radius, density, kn, kt, gamma_n, mu, t_end, h, planes,
                    gravity=0.0):
    """One sphere against several planes at once, each plane a contact of its own (own overlap,
    own tangential spring, the same law as `simulate`). planes: [(point, unit normal pointing to
    the sphere's side)]. Returns {"E_shear": [per plane], "impacts": [per plane], "v": v,
    "max_overlap": ...}: eq. 28 accumulated per contact with that contact's force."""
    mass = density * 4.0 / 3.0 * math.pi * radius ** 3
    inertia = 0.4 * mass * radius ** 2
    x, v, w = list(x0), list(v0), list(w0)
    xi = [[0.0, 0.0, 0.0] for _ in planes]
    touching = [False for _ in planes]
    e_shear = [0.0 for _ in planes]
    impacts = [0 for _ in planes]
    max_overlap = 0.0
    for _ in range(int(round(t_end / h))):
        force = [0.0, 0.0, -mass * gravity]
        torque = [0.0, 0.0, 0.0]
        for k, (point, n) in enumerate(planes):
            overlap = radius - _dot(_sub(x, point), n)
            if overlap <= 0.0:
                touching[k] = False
                xi[k] = [0.0, 0.0, 0.0]
                continue
            if not touching[k]:
                impacts[k] += 1
            touching[k] = True
            max_overlap = max(max_overlap, overlap)
            lever = _mul(-radius, n)
            v_contact = _add(v, _cross(w, lever))
            v_n = _dot(v_contact, n)
            v_t = _sub(v_contact, _mul(v_n, n))
            f_n = kn * overlap - gamma_n * mass * v_n
            xi[k] = _add(xi[k], _mul(h, v_t))
            xi[k] = _sub(xi[k], _mul(_dot(xi[k], n), n))
            spring = math.sqrt(_dot(xi[k], xi[k]))
            if kt * spring > mu * abs(f_n):
                f_t = _mul(-mu * abs(f_n) / spring, xi[k])
                xi[k] = _mul(-1.0 / kt, f_t)
            else:
                f_t = _mul(-kt, xi[k])
            power = _dot(f_t, v_t)
            if power < 0.0 and _dot(f_t, v) < 0.0:
                e_shear[k] -= power * h
            force = _add(force, _add(_mul(f_n, n), f_t))
            torque = _add(torque, _cross(lever, f_t))
        v = _add(v, _mul(h / mass, force))
        w = _add(w, _mul(h / inertia, torque))
        x = _add(x, _mul(h, v))
    return {"E_shear": e_shear, "impacts": impacts, "v": v, "max_overlap": max_overlap}

#!/usr/bin/env python3
"""cmg_time_optimal in Python: the suboptimal time-optimal law of NASA CR-66904, eqs. (38)-(41)
with (26) and (27), as a `service: python` participant (docs/python.md).

A re-implementation of controller_services/cmg_time_optimal/law/ (cmg_time_optimal_law.cpp,
cmg_gimbal_command.hpp) with the same floating-point operations in the same order, on Python
floats (IEEE doubles) and `math` (the same libm as std::cos, std::sin): its commands are
bit-identical to the C++ law's, so is a run's recording (tests/integration/python_participant_test.cpp).

Run by `cosim run` with the arguments of every service executable:
    cmg_time_optimal.py --name controller --run RUN_ID --dds cyclone --domain 0
The law alone: `command(x)` below, for any x with the CmgState fields (a cosim.CmgMeasurement).
"""
import math
import sys

# The controller's design values (CmgTimeOptimalLawParameters): the report's data.
H = 1000.0  # rotor angular momentum, ft-lb-s
IX = 40000.0  # platform inertia I_x, slug-ft^2
IY = 40000.0  # platform inertia I_y, slug-ft^2
I_GIMBALS = 13.0  # I = I11 + I22 + I33, slug-ft^2
ALPHA = math.pi / 36.0  # gimbal-rate bound, rad/s (5 deg/s)


def sgn(v):
    """sgn with sgn(0) = 0."""
    return float((v > 0.0) - (v < 0.0))


def switching_sign(p, v, eps, alpha_bar, as_printed):
    """The sign of the switching function of eq. (38) (eq. 39 with x3, x4, eps2)."""
    d = 2.0 * alpha_bar - eps * sgn(p) if as_printed else 2.0 * (alpha_bar - eps * sgn(p))
    if not d > 0.0:
        return sgn(v) if v != 0.0 else sgn(p)
    return sgn(p + v * abs(v) / d)


def command(x, alpha=ALPHA, as_printed=False, h=H, ix=IX, iy=IY, i_gimbals=I_GIMBALS):
    """(u1, u2, u3) for the measured state x (x1..x10 of eq. 22)."""
    c9 = math.cos(x.theta3)
    s9 = math.sin(x.theta3)
    # eq. (27): the coupling accelerations, frozen while the controls are chosen.
    eps1 = x.theta3_dot * (x.theta1 * c9 - x.theta2 * s9) * h / ix
    eps2 = x.theta3_dot * (x.theta2 * c9 + x.theta1 * s9) * h / iy
    # eqs. (38), (39): only the signs of W* = alpha_bar sgn[...] are needed.
    sigma1 = switching_sign(x.theta_x, x.theta_x_dot, eps1, alpha * h / ix, as_printed)
    sigma2 = switching_sign(x.theta_y, x.theta_y_dot, eps2, alpha * h / iy, as_printed)
    # eqs. (40), (41) and (26).
    u1 = alpha * s9 * sigma1 - alpha * c9 * sigma2
    u2 = alpha * s9 * sigma2 + alpha * c9 * sigma1
    u3 = -(h / i_gimbals) * (x.theta1 * u1 + x.theta2 * u2)
    return (u1, u2, u3)


def configure(p):
    """The participant: command of step k from the measurement of step k (feedthrough)."""
    alpha = float(p.setting("alpha", ALPHA))
    if not alpha > 0.0:
        p.fail("alpha", "must be > 0 (rad/s)")
    denominator = p.setting("denominator", "derived")
    if denominator not in ("derived", "as_printed"):
        p.fail("denominator", "must be derived or as_printed, got '%s'" % denominator)
    as_printed = denominator == "as_printed"
    measurement = p.input("measurement")
    out = p.output("command")
    # A function of the measurement of the step alone: a handover carries no state.
    p.declare_memoryless()

    def outputs(ctx):
        m = measurement.at(ctx.step)
        for f in m.fields:
            if not math.isfinite(getattr(m, f)):
                raise ValueError("measurement.%s of step %d is %r" % (f, ctx.step, getattr(m, f)))
        out.publish(ctx, command(m, alpha, as_printed))

    p.on_outputs(outputs)


if __name__ == "__main__":
    import cosim

    sys.exit(cosim.main(configure, "cmg_time_optimal.py: CMG time-optimal law in Python"))

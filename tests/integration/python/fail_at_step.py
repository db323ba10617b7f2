#!/usr/bin/env python3
"""A python participant for tests: the CMG law's ports, a zero command, and a Python exception
at step `settings.fail_at` (its message must be the failed step's)."""
import sys

import cosim


def configure(p):
    fail_at = int(p.setting("fail_at", 10))
    measurement = p.input("measurement")
    out = p.output("command")

    @p.on_outputs
    def outputs(ctx):
        measurement.at(ctx.step)
        if ctx.step == fail_at:
            raise ValueError("the law gave up at step %d" % ctx.step)
        out.publish(ctx, cosim.CmgCommand())


if __name__ == "__main__":
    sys.exit(cosim.main(configure))

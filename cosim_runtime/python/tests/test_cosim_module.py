"""The cosim module's value classes and the Python CMG law, without a run (ctest
cosim_python_module_test, label unit; PYTHONPATH=<build>/python)."""
import math
import os
import sys
import unittest

import numpy

import cosim

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "controller_services",
                                "cmg_time_optimal", "python"))
import cmg_time_optimal  # noqa: E402


class ValueClasses(unittest.TestCase):
    def test_fields_by_name_in_csv_order(self):
        c = cosim.CmgCommand(u1=1.5, u3=-2.0)
        self.assertEqual(cosim.CmgCommand.fields, ("u1", "u2", "u3"))
        self.assertEqual((c.u1, c.u2, c.u3), (1.5, 0.0, -2.0))
        c.u2 = 0.1 + 0.2  # the double itself, not a rounded copy
        self.assertEqual(c.u2, 0.1 + 0.2)
        self.assertEqual(c.to_dict(), {"u1": 1.5, "u2": 0.1 + 0.2, "u3": -2.0})
        self.assertTrue(numpy.array_equal(c.array(), numpy.array([1.5, 0.1 + 0.2, -2.0])))
        self.assertEqual(repr(cosim.CmgCommand(u1=0.5)), "CmgCommand(u1=0.5, u2=0.0, u3=0.0)")

    def test_unknown_field_is_refused(self):
        with self.assertRaises(TypeError):
            cosim.CmgCommand(u4=1.0)

    def test_what_publish_takes(self):
        want = cosim.CmgCommand(u1=1.0, u2=2.0, u3=3.0)
        self.assertEqual(cosim.CmgCommand.of((1.0, 2.0, 3.0)), want)
        self.assertEqual(cosim.CmgCommand.of([1, 2, 3]), want)
        self.assertEqual(cosim.CmgCommand.of(numpy.array([1.0, 2.0, 3.0])), want)
        self.assertEqual(cosim.CmgCommand.of({"u1": 1.0, "u2": 2.0, "u3": 3.0}), want)
        self.assertEqual(cosim.CmgCommand.of(want), want)
        with self.assertRaisesRegex(ValueError, "expected 3 numbers, got 2"):
            cosim.CmgCommand.of((1.0, 2.0))
        with self.assertRaisesRegex(ValueError, "has no field 'u3'"):
            cosim.CmgCommand.of({"u1": 1.0, "u2": 2.0})

    def test_every_periodic_type_is_a_class(self):
        for name in cosim.data_types():
            self.assertTrue(hasattr(cosim, name), name)
        self.assertNotIn("TendonPlan", cosim.data_types())


class PythonLaw(unittest.TestCase):
    def test_commands_nothing_at_the_origin(self):
        self.assertEqual(cmg_time_optimal.command(cosim.CmgMeasurement()), (0.0, 0.0, -0.0))

    def test_drives_theta_x_toward_the_origin(self):
        u1, u2, _ = cmg_time_optimal.command(cosim.CmgMeasurement(theta_x=7.5e-4))
        self.assertEqual(u1, 0.0)
        self.assertEqual(u2, math.pi / 36.0)


if __name__ == "__main__":
    unittest.main()

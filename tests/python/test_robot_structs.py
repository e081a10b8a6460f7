"""The robot module's ctypes mirrors match demoplan.h, and the raw prototypes work:
struct sizes as the *_def_init functions write them, and FK through lib."""

import ctypes
import os
import unittest
from ctypes import byref

from demoplan import _structs
from demoplan._lib import lib

from _support import SOURCE_DIR, TestCase, requires_symbols

NEXTAGE = os.path.join(SOURCE_DIR, "examples", "robots", "nextage_like.urdf").encode()


@requires_symbols("dp_robot_def_init", "dp_robot_plan_def_init", "dp_plan_robot")
class RobotStructTest(TestCase):
    def test_def_sizes_are_what_the_library_writes(self):
        for cls, init in ((_structs.RobotDef, lib.dp_robot_def_init),
                          (_structs.IkDef, lib.dp_ik_def_init),
                          (_structs.TimingDef, lib.dp_timing_def_init),
                          (_structs.RobotPlanDef, lib.dp_robot_plan_def_init)):
            d = cls()
            init(byref(d))
            self.assertEqual(d.struct_size, ctypes.sizeof(cls), cls.__name__)
        d = _structs.RobotPlanDef()
        lib.dp_robot_plan_def_init(byref(d))
        self.assertEqual((d.rate_hz, d.self_collision, d.check_held_object), (100.0, 1, 1))
        self.assertEqual(list(d.world_T_base), [0, 0, 0, 1, 0, 0, 0])
        self.assertEqual(ctypes.sizeof(_structs.RobotContactC), 16)
        self.assertEqual(ctypes.sizeof(_structs.RobotPlanReportC), 64)

    def test_fk_through_the_prototypes(self):
        d = _structs.RobotDef()
        lib.dp_robot_def_init(byref(d))
        d.base_link = b"WAIST"
        d.tip_link = b"RARM_JOINT5_Link"
        robot = ctypes.POINTER(_structs.RobotC)()
        lib.dp_robot_load_urdf(NEXTAGE, byref(d), byref(robot))
        try:
            self.assertEqual(lib.dp_robot_dof(robot), 7)
            q = (ctypes.c_double * 7)()
            pose = (ctypes.c_double * 7)()
            lib.dp_robot_fk(robot, q, 7, pose)
            # All zeros: the right hand hangs below the shoulder (z 0.37), right of the
            # centre, the arm tilted inwards by the shoulder's 15 degrees.
            self.assertLess(pose[1], -0.05)
            self.assertLess(pose[2], 0.0)
            self.assertAlmostEqual(pose[3] ** 2 + pose[4] ** 2 + pose[5] ** 2 + pose[6] ** 2, 1.0)
            contact = _structs.RobotContactC()
            lib.dp_robot_check(robot, None, None, q, 7, byref(contact))
            self.assertIn(contact.colliding, (0, 1))
        finally:
            lib.dp_robot_destroy(robot)


if __name__ == "__main__":
    unittest.main()

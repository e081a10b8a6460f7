"""Robot: URDF models, info, FK, IK and collision checks, on the project's Nextage-like
model and the real UR5e of ../shared/robots."""

import os
import tempfile
import unittest

import demoplan

from _support import SOURCE_DIR, TestCase, needs_numpy, np, shared_path

NEXTAGE = os.path.join(SOURCE_DIR, "examples", "robots", "nextage_like.urdf")
ARM = ("WAIST", "RARM_JOINT5_Link")
REST = {"LARM_JOINT1": -0.01, "LARM_JOINT2": -1.57}


def ur5e():
    urdf = shared_path("robots", "ur5e", "ur_description", "urdf", "ur5e.urdf")
    return demoplan.Robot.load(urdf, "base", "tool0",
                               package_dirs=[shared_path("robots", "ur5e")], require_meshes=0)


class Ur5eTest(TestCase):
    def test_fk_at_zero_is_the_official_position(self):
        with ur5e() as robot:
            self.assertEqual(robot.dof, 6)
            pose = robot.fk([0.0] * 6)
            # ../shared/robots/README: base -> tool0 at all joints zero.
            for got, want in zip(pose[:3], (-0.8172, -0.2329, 0.0628)):
                self.assertAlmostEqual(got, want, delta=5e-4)

    @needs_numpy
    def test_ik_reaches_random_reachable_poses(self):
        rng = np.random.default_rng(3)
        with ur5e() as robot:
            solved = 0
            for _ in range(20):
                q = rng.uniform(-1.5, 1.5, 6)
                target = robot.fk(q)
                result = robot.ik(target, random_seed=7, max_attempts=50)
                self.assertEqual(len(result.q), 6)
                if result.solved:
                    solved += 1
                    self.assertPoseClose(robot.fk(result.q), target, tol=1e-4)
                    self.assertLess(result.position_error, 1e-4)
            self.assertGreaterEqual(solved, 19)

    def test_joint_limits_file_and_info(self):
        urdf = shared_path("robots", "ur5e", "ur_description", "urdf", "ur5e.urdf")
        with tempfile.TemporaryDirectory() as work:
            limits = os.path.join(work, "joint_limits.yaml")
            with open(limits, "w") as f:  # MoveIt's format
                f.write("default_velocity_scaling_factor: 0.5\n"
                        "default_acceleration_scaling_factor: 0.25\njoint_limits:\n"
                        "  elbow_joint:\n    has_velocity_limits: true\n    max_velocity: 1.25\n"
                        "    has_acceleration_limits: true\n    max_acceleration: 2.5\n")
            with demoplan.Robot.load(urdf, "base", "tool0", require_meshes=0,
                                     joint_limits_path=limits) as robot:
                velocity, acceleration = robot.chain_limits
                names = robot.chain_joint_names
                elbow = names.index("elbow_joint")
                self.assertEqual((velocity[elbow], acceleration[elbow]), (1.25, 2.5))
                self.assertEqual(acceleration[0], 0.0)  # not given: URDF has none
                self.assertEqual(robot.default_scaling, (0.5, 0.25))
                info = robot.info()
        self.assertEqual(info["dof"], 6)
        self.assertEqual(info["chain"][0], "shoulder_pan_joint")
        self.assertIn("tool0", info["links"])


class NextageTest(TestCase):
    def setUp(self):
        self.robot = demoplan.Robot.load(NEXTAGE, *ARM)

    def tearDown(self):
        self.robot.close()

    def test_model_and_chain(self):
        r = self.robot
        self.assertEqual(r.name, "nextage_like")
        self.assertEqual(r.chain_joint_names,
                         ["CHEST_JOINT0"] + ["RARM_JOINT%d" % i for i in range(6)])
        joint = next(j for j in r.joints if j.name == "RARM_JOINT2")
        self.assertEqual(joint.type, "revolute")
        self.assertTrue(joint.has_position_limits)
        self.assertLess(joint.lower, joint.upper)
        middle = r.middle()
        self.assertAlmostEqual(middle[3], 0.5 * (joint.lower + joint.upper))

    def test_fk_and_ik_round_trip(self):
        q = [0.1, 0.1, 0.1, -0.5, 0.1, 0.1, 0.1]
        target = self.robot.fk(q)
        result = self.robot.ik(target, seed=q)
        self.assertTrue(result.solved)
        self.assertEqual(result.attempts, 1)  # the seed is the answer
        self.assertPoseClose(self.robot.fk(result.q), target, tol=1e-6)

    def test_check_names_the_colliding_links(self):
        # All zeros: the left arm hangs into the waist.
        contact = self.robot.check([0.0] * 7)
        self.assertTrue(contact.colliding)
        self.assertEqual({contact.link, contact.other_link}, {"WAIST", "LARM_JOINT3_Link"})
        self.assertEqual(contact.obstacle, -1)
        # With the left arm raised out of the way (rest_joints), the middle is free.
        with demoplan.Robot.load(NEXTAGE, *ARM, rest_joints=REST) as raised:
            free = raised.check(raised.middle())
        self.assertFalse(free.colliding)
        self.assertIsNone(free.link)
        self.assertTrue(self.robot.check(self.robot.middle()).colliding)

    def test_collision_pairs(self):
        checked = self.robot.collision_pairs()
        disabled = self.robot.collision_pairs(disabled=True)
        self.assertTrue(checked and disabled)
        self.assertTrue(all(reason is None for _, _, reason in checked))
        self.assertIn(("WAIST", "CHEST_JOINT0_Link", "adjacent"), disabled)

    def test_errors_carry_status_and_message(self):
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", self.robot.fk, [0, 0, 0, 0.1, 0, 0, 0])
        self.assertIn("RARM_JOINT2", e.message)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", self.robot.fk, [0.0] * 6)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.Robot.load, NEXTAGE, "WAIST", "nope")
        self.assertStatus("DP_ERR_IO", demoplan.Robot.load, "/nonexistent.urdf")
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.Robot.load, NEXTAGE, *ARM, bogus=1)

    def test_from_urdf_string_is_the_same_model(self):
        with open(NEXTAGE) as f:
            xml = f.read()
        with demoplan.Robot.from_urdf_string(xml, os.path.dirname(NEXTAGE), *ARM) as robot:
            self.assertEqual(robot.chain_joint_names, self.robot.chain_joint_names)
            q = [0.1, 0.1, 0.1, -0.5, 0.1, 0.1, 0.1]
            self.assertPoseClose(robot.fk(q), self.robot.fk(q), tol=0)
        self.assertStatus("DP_ERR_PARSE", demoplan.Robot.from_urdf_string, "<robot", None)

    def test_closed_robot_refuses(self):
        with demoplan.Robot.load(NEXTAGE, *ARM) as robot:
            pass
        self.assertTrue(robot.closed)
        self.assertStatus("DP_ERR_INVALID_STATE", robot.fk, [0.0] * 7)


if __name__ == "__main__":
    unittest.main()

"""The binding's result records (KeyPose, Contact, JointInfo...) keep what frozen
dataclasses gave: construction by position or keyword, immutability, equality by
fields (numpy arrays compared whole), repr, _asdict, pickling."""

import pickle
import unittest

import demoplan
from demoplan import _arrays


class RecordTest(unittest.TestCase):
    def key_pose(self, **changes):
        fields = dict(rank=1, index=7, t=0.5, value=0.1, fitted=0.11, derivative=-2.0,
                      pose=[0, 0, 0, 1, 0, 0, 0])
        fields.update(changes)
        return demoplan.KeyPose(**fields)

    def test_positional_and_keyword_construction_agree(self):
        a = self.key_pose()
        b = demoplan.KeyPose(1, 7, 0.5, 0.1, 0.11, -2.0, [0, 0, 0, 1, 0, 0, 0])
        self.assertEqual(a, b)
        self.assertEqual(a.index, 7)
        self.assertEqual(list(a._asdict()), ["rank", "index", "t", "value", "fitted",
                                             "derivative", "pose"])

    def test_wrong_construction_is_a_type_error(self):
        with self.assertRaisesRegex(TypeError, "missing pose"):
            demoplan.KeyPose(1, 7, 0.5, 0.1, 0.11, -2.0)
        with self.assertRaisesRegex(TypeError, "no field 'colour'"):
            self.key_pose(colour=1)
        with self.assertRaisesRegex(TypeError, "given twice"):
            demoplan.KeyPose(1, 7, 0.5, 0.1, 0.11, -2.0, [], rank=2)

    def test_immutable(self):
        kp = self.key_pose()
        with self.assertRaises(AttributeError):
            kp.rank = 2
        with self.assertRaises(AttributeError):
            del kp.rank
        with self.assertRaises(AttributeError):
            kp.extra = 1  # slots: no instance dict

    def test_equality_by_fields_and_type(self):
        self.assertNotEqual(self.key_pose(), self.key_pose(derivative=-2.5))
        obstacle = demoplan.Obstacle(name="a", pose=[0, 0, 0, 1, 0, 0, 0], triangles=12)
        self.assertNotEqual(obstacle, self.key_pose())
        with self.assertRaises(TypeError):
            hash(obstacle)  # like a frozen dataclass holding lists: not hashable by content

    def test_numpy_fields_compare_whole(self):
        if not _arrays.HAVE_NUMPY:
            self.skipTest("numpy not installed")
        import numpy as np
        a = self.key_pose(pose=np.array([0.0, 0, 0, 1, 0, 0, 0]))
        self.assertEqual(a, self.key_pose(pose=np.array([0.0, 0, 0, 1, 0, 0, 0])))
        self.assertNotEqual(a, self.key_pose(pose=np.array([0.0, 0, 1, 1, 0, 0, 0])))

    def test_repr_names_fields(self):
        text = repr(demoplan.RobotContact(colliding=True, link="arm", other_link=None,
                                          obstacle=-1))
        self.assertEqual(text, "RobotContact(colliding=True, link='arm', other_link=None, "
                               "obstacle=-1)")

    def test_pickle_round_trip(self):
        kp = self.key_pose()
        self.assertEqual(pickle.loads(pickle.dumps(kp)), kp)


if __name__ == "__main__":
    unittest.main()

"""Ownership of C handles: freed once, deterministically, and safe to share."""

import copy
import gc
import pickle
import threading
import unittest

import demoplan
from demoplan.demo import Demo

from _support import TestCase

POSES = [[0.01 * i, 0.0, 0.001 * i * i, 1.0, 0.0, 0.0, 0.0] for i in range(40)]


class CountingDestroy:
    """Replaces a wrapper class's destroy function and counts the calls per pointer."""

    def __init__(self, cls):
        self.cls, self.original, self.calls = cls, cls.__dict__["_destroy"], []

    def __enter__(self):
        original = self.original

        def destroy(ptr):
            from demoplan._lib import ffi
            self.calls.append(int(ffi.cast("uintptr_t", ptr)))
            original(ptr)
        self.cls._destroy = staticmethod(destroy)
        return self

    def __exit__(self, *exc):
        self.cls._destroy = self.original


class HandleTest(TestCase):
    def test_close_is_idempotent(self):
        with CountingDestroy(Demo) as counter:
            demo = Demo.from_poses(POSES)
            self.assertFalse(demo.closed)
            demo.close()
            demo.close()
            self.assertTrue(demo.closed)
            del demo
            gc.collect()
        self.assertEqual(len(counter.calls), 1)

    def test_garbage_collection_frees(self):
        with CountingDestroy(Demo) as counter:
            for _ in range(25):
                Demo.from_poses(POSES)
            gc.collect()
        self.assertEqual(len(counter.calls), 25)

    def test_context_manager_frees_once_even_on_error(self):
        with CountingDestroy(Demo) as counter:
            with self.assertRaises(ZeroDivisionError):
                with Demo.from_poses(POSES) as demo:
                    1 / 0
            self.assertTrue(demo.closed)
            del demo
            gc.collect()
        self.assertEqual(len(counter.calls), 1)

    def test_use_after_close(self):
        demo = Demo.from_poses(POSES)
        demo.close()
        e = self.assertStatus("DP_ERR_INVALID_STATE", len, demo)
        self.assertIn("closed", e.message)
        self.assertStatus("DP_ERR_INVALID_STATE", lambda: demo.poses)
        self.assertStatus("DP_ERR_INVALID_STATE", demoplan.rank, demo)
        with self.assertRaises(demoplan.DemoplanError):
            with demo:
                pass
        self.assertIn("closed", repr(demo))

    def test_ranking_outlives_its_demo(self):
        demo = Demo.from_poses(POSES)
        ranking = demoplan.rank(demo, "z", "poly:2")
        demo.close()
        del demo
        gc.collect()
        self.assertEqual(ranking.keyposes[0].index, 39)
        self.assertEqual(len(ranking.curve(10)[0]), 10)

    def test_copies_share_and_pickling_is_refused(self):
        with CountingDestroy(Demo) as counter:
            demo = Demo.from_poses(POSES)
            self.assertIs(copy.copy(demo), demo)
            self.assertIs(copy.deepcopy({"d": demo})["d"], demo)
            with self.assertRaises(TypeError):
                pickle.dumps(demo)
            del demo
            gc.collect()
        self.assertEqual(len(counter.calls), 1)

    def test_failed_construction_frees_nothing(self):
        with CountingDestroy(Demo) as counter:
            self.assertStatus("DP_ERR_TOO_FEW_POSES", Demo.from_poses, POSES[:1])
            gc.collect()
        self.assertEqual(counter.calls, [])

    def test_demo_shared_across_threads(self):
        demo = Demo.from_poses(POSES)
        expected = [kp.index for kp in demoplan.rank(demo, "z", "poly:3").keyposes]
        results, errors = [], []

        def work():
            try:
                for _ in range(20):
                    results.append([kp.index for kp in demoplan.rank(demo, "z", "poly:3").keyposes])
            except Exception as e:  # reported below
                errors.append(e)
        threads = [threading.Thread(target=work) for _ in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        self.assertEqual(len(results), 80)
        self.assertTrue(all(r == expected for r in results))

    def test_errors_are_per_thread(self):
        # Two threads fail differently at the same time; each sees its own message.
        seen = {"a": set(), "b": set()}
        start = threading.Barrier(2)

        def fail(name, rpy):
            start.wait()
            for _ in range(300):
                try:
                    demoplan.rpy_to_quat(rpy)
                except demoplan.DemoplanError as e:
                    seen[name].add((e.name, "rpy" in e.message))
        threads = [threading.Thread(target=fail, args=("a", None)),
                   threading.Thread(target=fail, args=("b", [float("nan"), 0, 0]))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(seen, {"a": {("DP_ERR_NULL_POINTER", True)},
                                "b": {("DP_ERR_NOT_FINITE", True)}})

if __name__ == "__main__":
    unittest.main()

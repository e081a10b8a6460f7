"""The log callback: installation, levels, lifetime of the cffi callback, threads."""

import gc
import logging
import os
import sys
import tempfile
import threading
import unittest

import demoplan

from _support import MESH_SYMBOLS, TestCase, requires_symbols

# An OBJ cube with one line primitive: loading it logs a DP_LOG_WARNING.
OBJ_WITH_LINE = "".join("v %d %d %d\n" % (x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1))
OBJ_WITH_LINE += "f 1 2 4\nf 1 4 3\nf 5 7 8\nf 5 8 6\nl 1 8\n"


class LogSettingsTest(TestCase):
    def tearDown(self):
        demoplan.set_log_callback(None)

    def test_bad_levels(self):
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.set_log_callback,
                              lambda level, message: None, 4)
        self.assertIn("min_level", e.message)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.set_log_callback, None, -1)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.set_log_callback, print, "loud")

    def test_not_callable(self):
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.set_log_callback, 42)

    def test_a_failed_install_keeps_the_previous_sink(self):
        from demoplan import log
        first = lambda level, message: None  # noqa: E731
        demoplan.set_log_callback(first)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.set_log_callback, print, 9)
        self.assertIs(log._sink, first)


@requires_symbols(*MESH_SYMBOLS)
class LogDeliveryTest(TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "line.obj")
        with open(self.path, "w") as f:
            f.write(OBJ_WITH_LINE)

    def tearDown(self):
        demoplan.set_log_callback(None)
        self.dir.cleanup()

    def test_messages_reach_a_sink_after_garbage_collection(self):
        got = []
        demoplan.set_log_callback(lambda level, message: got.append((level, message)), "warning")
        gc.collect()  # the C side must still hold a live function pointer
        demoplan.Mesh.load(self.path)
        self.assertEqual(len(got), 1, got)
        self.assertEqual(got[0][0], demoplan.LOG_WARNING)
        self.assertIn("line.obj", got[0][1])

    def test_levels_by_number_and_name(self):
        # The mesh's dropped line is one DP_LOG_WARNING: delivered at debug..warning only.
        for level, delivered in ((demoplan.LOG_DEBUG, True), ("info", True), ("WARNING", True),
                                 ("error", False), (demoplan.LOG_ERROR, False)):
            got = []
            demoplan.set_log_callback(lambda lvl, message: got.append(lvl), level)
            demoplan.Mesh.load(self.path)
            self.assertEqual(got, [demoplan.LOG_WARNING] if delivered else [], level)

    def test_min_level_filters(self):
        got = []
        demoplan.set_log_callback(lambda level, message: got.append(level), "error")
        demoplan.Mesh.load(self.path)
        self.assertEqual(got, [])

    def test_none_restores_silence(self):
        got = []
        demoplan.set_log_callback(lambda level, message: got.append(level))
        demoplan.set_log_callback(None)
        demoplan.Mesh.load(self.path)
        self.assertEqual(got, [])

    def test_sink_runs_on_the_calling_thread(self):
        threads = []
        demoplan.set_log_callback(lambda level, message: threads.append(threading.get_ident()))
        worker = threading.Thread(target=demoplan.Mesh.load, args=(self.path,))
        worker.start()
        worker.join()
        self.assertEqual(threads, [worker.ident])

    def test_a_raising_sink_does_not_break_the_call(self):
        unraisable = []
        old_hook = sys.unraisablehook
        sys.unraisablehook = unraisable.append

        def sink(level, message):
            raise RuntimeError("sink failed")
        demoplan.set_log_callback(sink)
        try:
            mesh = demoplan.Mesh.load(self.path)
        finally:
            sys.unraisablehook = old_hook
        self.assertEqual(mesh.triangle_count, 4)
        self.assertEqual(len(unraisable), 1)
        self.assertIsInstance(unraisable[0].exc_value, RuntimeError)

    def test_log_to_logging(self):
        demoplan.log_to_logging()
        with self.assertLogs("demoplan", logging.WARNING) as logs:
            demoplan.Mesh.load(self.path)
        self.assertIn("dropped", logs.output[0])


if __name__ == "__main__":
    unittest.main()

"""report.html of `demoplan run` (dp_task_result_write_report): a self-contained page
whose every SVG parses as XML and carries its axes, a failed run's page saying what is
missing, and the page rendered by a real browser (headless Chromium) into a screenshot
that is not blank. Without chromium the browser test skips (fails under CI=true, where
.ci/run installs it: scripts/install-deps --browser)."""

import os
import re
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

from _cli import L_DEMO, L_SCENE, NEXTAGE, SOURCE_DIR, CliTestCase, run
from _png_rgb import read_png

CSV_TASK = os.path.join(SOURCE_DIR, "examples", "tasks", "l_insertion_csv.json")
SVG_NS = "{http://www.w3.org/2000/svg}"
SVG_RE = re.compile(r"<svg\b.*?</svg>", re.S)


def svgs(page):
    """{id: parsed <svg> element} of every inline SVG of the page."""
    out = {}
    for text in SVG_RE.findall(page):
        root = ET.fromstring(text)  # raises on malformed XML
        out[root.get("id")] = root
    return out


def texts(root):
    return [t.text or "" for t in root.iter(SVG_NS + "text")]


def chromium():
    return os.environ.get("DEMOPLAN_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


class ReportTest(CliTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = tempfile.mkdtemp(prefix="demoplan_report_")
        r = run("run", CSV_TASK, "--out", cls.out)
        assert r.returncode == 0, r.stderr
        cls.html = os.path.join(cls.out, "report.html")
        with open(cls.html, encoding="utf-8") as f:
            cls.page = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, True)

    def test_page_is_self_contained(self):
        self.assertTrue(self.page.startswith("<!DOCTYPE html>"))
        self.assertNotIn("<script", self.page)
        self.assertNotIn("<link", self.page)
        self.assertNotIn("<img", self.page)
        # The only address is the SVG namespace's, which is a name, not a fetch.
        self.assertEqual(set(re.findall(r"https?://[^\"' )]+", self.page)), {"http://www.w3.org/2000/svg"})
        self.assertEqual(re.findall(r"url\((?!#)", self.page), [])

    def test_every_svg_parses_and_has_its_axes(self):
        figures = svgs(self.page)
        self.assertEqual(sorted(figures), ["clearance", "joints", "path", "ranking"])
        for name, root in figures.items():
            self.assertEqual(root.tag, SVG_NS + "svg")
            self.assertEqual(root.get("version"), "1.1")
            self.assertTrue(root.find(SVG_NS + "title").text, name)
        self.assertIn("time (s)", texts(figures["ranking"]))
        path_labels = texts(figures["path"])
        for label in ["x (mm)", "y (mm)", "z (mm)", "xy projection", "xz projection", "yz projection",
                      "obstacles", "planned path", "before shortcuts", "demonstration", "start", "goal", "used key pose (#index)"]:
            self.assertIn(label, path_labels)
        self.assertIn("clearance (mm)", texts(figures["clearance"]))
        joint_labels = texts(figures["joints"])
        self.assertIn("velocity (rad/s)", joint_labels)
        self.assertIn("RARM_JOINT0: position", joint_labels)
        self.assertIn("upper limit", joint_labels)
        # One polyline per joint and quantity: 7 joints, positions and velocities.
        self.assertEqual(len(list(figures["joints"].iter(SVG_NS + "polyline"))), 14)

    def test_stage_report_is_on_the_page(self):
        for stage in ["scene", "robot", "demonstration", "ranking", "plan", "trajectory"]:
            self.assertIn("<td>%s</td>" % stage, self.page)
        self.assertIn('<span class="ok">solved</span>', self.page)
        self.assertIn("validity_checks = ", self.page)

    def test_failed_run_page_says_what_is_missing(self):
        task = os.path.join(self.tmp, "task.json")
        with open(task, "w") as f:
            f.write('{"format": "demoplan.task", "version": 1, "demonstration": "%s", "scene": "%s",'
                    ' "robot": {"urdf": "%s", "tip_link": "NO_SUCH_LINK"}}' % (L_DEMO, L_SCENE, NEXTAGE))
        out = os.path.join(self.tmp, "out")
        r = run("run", task, "--out", out)
        self.assertEqual(r.returncode, 1, r.stderr)
        with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
            page = f.read()
        self.assertIn("DP_ERR_UNKNOWN_NAME", page)
        self.assertIn("No ranking: the ranking stage did not run (the robot stage failed).", page)
        self.assertIn("No trajectory: the trajectory stage did not run", page)
        self.assertEqual(sorted(svgs(page)), ["path"])  # the scene loaded: its obstacles are drawn

    def test_chromium_renders_a_page_that_is_not_blank(self):
        exe = chromium()
        if not exe:
            reason = "chromium is not installed (apt-get install chromium, or scripts/install-deps --browser)"
            if os.environ.get("CI", "").lower() == "true":
                self.fail(reason + ": CI must run the browser test")
            self.skipTest(reason)
        shot = os.path.join(self.tmp, "report.png")
        home = os.path.join(self.tmp, "home")
        os.makedirs(home)
        args = [exe, "--headless", "--disable-gpu", "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--disable-quic", "--hide-scrollbars",
                "--user-data-dir=" + os.path.join(self.tmp, "profile"), "--window-size=1150,1600",
                "--screenshot=" + shot, "file://" + os.path.abspath(self.html)]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium refuses to run as root with its sandbox
        env = dict(os.environ, HOME=home)
        r = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, timeout=120,
                           universal_newlines=True)
        self.assertTrue(os.path.isfile(shot), "no screenshot; chromium exit %d:\n%s" % (r.returncode, r.stderr[-3000:]))
        width, height, bpp, pixels = read_png(shot)
        self.assertEqual((width, height), (1150, 1600))
        non_white = orange = blue = 0
        for i in range(0, len(pixels), bpp):
            red, green, b = pixels[i], pixels[i + 1], pixels[i + 2]
            if red < 235 or green < 235 or b < 235:
                non_white += 1
            if red > 215 and 90 < green < 160 and b < 70:
                orange += 1  # the fit and the planned path (#ff7f0e)
            if red < 70 and 90 < green < 150 and b > 150:
                blue += 1  # the demonstration (#1f77b4)
        total = width * height
        # Text, tables, grids and curves: a blank or unstyled page has far fewer.
        self.assertGreater(non_white / total, 0.03, "only %d of %d pixels are not white" % (non_white, total))
        self.assertGreater(orange, 200, "the orange curves are not drawn")
        self.assertGreater(blue, 200, "the blue demonstration is not drawn")


if __name__ == "__main__":
    unittest.main()

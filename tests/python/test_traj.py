"""The Python module (python/traj) against the CLI: summary() equals `traj summary`'s
JSON for every shipped scenario (parsed from identical text: the same doubles), run()'s
columns equal `traj run`'s CSV number for number, a bad scenario raises ScenarioError
with the CLI's message, and threads give the single-threaded answers.

usage: test_traj.py TRAJ SOURCE_DIR   (PYTHONPATH holds python/, TRAJ_LIBRARY libtraj.so)
"""
import csv
import io
import json
import pathlib
import subprocess
import sys
import threading
import unittest

import traj

TRAJ = sys.argv[1] if len(sys.argv) > 1 else "traj"
SOURCE = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ".")
SCENARIOS = sorted((SOURCE / "scenarios").glob("*.json"))


def cli(*args, stdin=None):
    return subprocess.run([TRAJ, *args], input=stdin, capture_output=True, text=True, check=False)


class Summary(unittest.TestCase):
    def test_every_shipped_scenario_equals_the_cli(self):
        self.assertGreaterEqual(len(SCENARIOS), 40)
        for path in SCENARIOS:
            with self.subTest(scenario=path.name):
                done = cli("summary", str(path))
                self.assertEqual(done.returncode, 0, done.stderr)
                want = [json.loads(line) for line in done.stdout.splitlines()]
                got = traj.summary(path)
                self.assertEqual(got if isinstance(got, list) else [got], want)

    def test_dict_string_and_list(self):
        shot = {"launch": {"speed": 50, "angle": 45}}
        one = traj.summary(shot)
        self.assertEqual(one["range"], traj.summary(json.dumps(shot))["range"])
        self.assertEqual(one["range"], 255.10204081632648)  # the CLI's number for the book's Table 6-1 shot
        many = traj.summary([shot, {"launch": {"speed": 25, "angle": 45}}])
        self.assertEqual(len(many), 2)
        self.assertAlmostEqual(many[1]["range"], one["range"] / 4, delta=1e-12 * one["range"])
        # As the CLI's array: the same records, each unnamed one named by its place ("scenario2").
        apart = [traj.summary(m) for m in (shot, {"launch": {"speed": 25, "angle": 45}})]
        self.assertEqual([m["name"] for m in many], ["scenario1", "scenario2"])
        self.assertEqual([{**m, "name": None} for m in many], [{**m, "name": None} for m in apart])
        with self.assertRaises(traj.ScenarioError) as caught:
            traj.summary([shot, {"launch": {"speed": -5}}])
        self.assertTrue(str(caught.exception).startswith("scenario: [1].launch.speed: "), str(caught.exception))

    def test_a_bad_scenario_raises_the_cli_message(self):
        bad = '{"launch": {"speed": -5, "angle": 45}}'
        done = cli("summary", "-", stdin=bad)
        self.assertEqual(done.returncode, 2)
        with self.assertRaises(traj.ScenarioError) as caught:
            traj.summary(bad)
        message = str(caught.exception)
        self.assertTrue(message.startswith("scenario: launch.speed: "), message)
        self.assertIn(message[len("scenario"):], done.stderr)  # the CLI names it "-:1"

    def test_an_unreadable_file_raises(self):
        with self.assertRaises(traj.ScenarioError) as caught:
            traj.summary(SOURCE / "scenarios" / "no_such.json")
        self.assertIn("no_such.json", str(caught.exception))

    def test_threads_give_the_same_answers(self):
        names = [SOURCE / "scenarios" / n for n in ("golf_slice.json", "rifle_308_g1.json", "model_rocket.json")]
        want = [traj.summary(p) for p in names]
        bad = []

        def work(k):
            for i in range(6):
                if traj.summary(names[(k + i) % 3]) != want[(k + i) % 3]:
                    bad.append(k)

        threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(bad, [])


class Run(unittest.TestCase):
    def test_columns_equal_the_csv(self):
        for name in ("same_level_si.json", "baseball_curveball.json", "golf_slice.json", "model_rocket_parachute.json"):
            with self.subTest(scenario=name):
                path = SOURCE / "scenarios" / name
                done = cli("run", str(path), "--interval", "0.25")
                self.assertEqual(done.returncode, 0, done.stderr)
                rows = list(csv.reader(io.StringIO(done.stdout)))
                header, body = rows[0], rows[1:]
                cols = traj.run(path, interval=0.25)
                self.assertEqual(list(cols), header)
                for j, name_j in enumerate(header):
                    got = list(cols[name_j])
                    self.assertEqual(len(got), len(body))
                    if name_j == "event":
                        self.assertEqual([g or "" for g in got], [r[j] for r in body])
                    else:
                        self.assertEqual([float(g) for g in got], [float(r[j]) for r in body], name_j)

    def test_a_file_of_several_gives_a_list(self):
        runs = traj.run(SOURCE / "scenarios" / "fig6-10_cannon.json", interval=0.5)
        done = cli("summary", str(SOURCE / "scenarios" / "fig6-10_cannon.json"))
        self.assertEqual(len(runs), len(done.stdout.splitlines()))
        self.assertGreater(len(runs), 1)

    def test_with_summary(self):
        cols, summ = traj.run({"launch": {"speed": 50, "angle": 45}}, interval=0.5, with_summary=True)
        self.assertEqual(summ["status"], "impact")
        self.assertEqual(float(cols["t"][-1]), summ["time_of_flight"])
        self.assertEqual(float(cols["t"][1]), 0.5)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=1)

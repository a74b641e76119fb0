"""`import rad` from Debian's /usr/bin/python3 against the build (PYTHONPATH=build/python).

Runs with `python3 -m unittest` from CTest (python_module); RAD and RAD_SOURCE_DIR name the
rad program and the source tree.
"""
import csv
import json
import os
import tempfile
import threading
import unittest

import numpy

import rad

SOURCE = os.environ["RAD_SOURCE_DIR"]
E2E = os.path.join(SOURCE, "tests", "scenarios", "runner", "data")
PAIN = os.path.join(E2E, "e2e_pain.yaml")


class Scenarios(unittest.TestCase):
    def test_load(self):
        s = rad.load_scenario(PAIN)
        self.assertEqual(s.name, "e2e_pain")
        self.assertEqual(len(s), len(s.trial_ids))
        self.assertEqual(s.source_file, PAIN)

    def test_errors_carry_file_line_column(self):
        with self.assertRaises(rad.ConfigError) as caught:
            rad.parse_scenario("set: x\ntrials:\n  - id: a\n    seed: 1\n    bogus: 2\n", "mine.yaml")
        e = caught.exception
        self.assertIsInstance(e, ValueError)
        self.assertEqual((e.file, e.line), ("mine.yaml", 5))
        self.assertGreater(e.column, 0)
        self.assertIn("bogus", str(e))
        with self.assertRaises(rad.ConfigError) as caught:
            rad.parse_scenario("set: [unclosed\n", "broken.yaml")
        self.assertEqual(caught.exception.file, "broken.yaml")
        with self.assertRaises(rad.ConfigError):
            rad.load_scenario("/no/such/scenario.yaml")


class Trials(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.set = rad.load_scenario(PAIN)
        cls.scratch = tempfile.TemporaryDirectory(prefix="rad-python-test-")
        cls.out = cls.scratch.name
        cls.result = rad.run_trial(cls.set, out=cls.out)

    @classmethod
    def tearDownClass(cls):
        cls.scratch.cleanup()

    def test_result_matches_the_files_it_wrote(self):
        r = self.result
        self.assertEqual(r.error, "")
        trial = os.path.join(self.out, r.set, r.id)
        with open(os.path.join(trial, "summary.json")) as f:
            self.assertEqual(r.summary, json.load(f))
        self.assertEqual(r.outcome, r.summary["outcome"])
        with open(os.path.join(trial, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        ts = r.timeseries
        self.assertEqual(len(ts), len(rows))
        self.assertEqual(list(ts.dtype.names), list(rows[0].keys()))
        numpy.testing.assert_allclose(ts.force_n, [float(x["force_n"]) for x in rows], atol=1e-4)
        numpy.testing.assert_allclose(ts["time_s"], [float(x["time_s"]) for x in rows], atol=1e-3)
        self.assertEqual(list(ts.state), [x["state"] for x in rows])
        with open(os.path.join(trial, "events.jsonl")) as f:
            lines = [json.loads(l) for l in f]
        events = [l for l in lines if l["type"] != "chat"]
        self.assertEqual([e["type"] for e in r.events], [e["type"] for e in events])
        for mine, logged in zip(r.events, events):
            for key, value in mine.items():  # the typed fields; the log adds a "text"
                self.assertEqual(value, logged[key], (key, mine, logged))
        self.assertEqual([c["text"] for c in r.chat], [l["text"] for l in lines if l["type"] == "chat"])
        with open(os.path.join(trial, "verification.json")) as f:
            self.assertEqual(r.verdict["holds"], json.load(f)["holds"])
        self.assertTrue(os.path.exists(os.path.join(self.out, "index.html")))

    def test_a_trial_folder_reads_back_the_same(self):
        r = self.result
        back = rad.load_trial(os.path.join(self.out, r.set, r.id))
        self.assertEqual((back.set, back.id, back.outcome), (r.set, r.id, r.outcome))
        self.assertEqual(back.summary, r.summary)
        self.assertEqual(back.verdict["holds"], r.verdict["holds"])
        self.assertEqual(len(back.events), len(r.events))
        for a, b in zip(back.events, r.events):
            self.assertEqual(a["type"], b["type"])
            self.assertAlmostEqual(a["time_s"], b["time_s"], places=3)
        self.assertEqual([c["text"] for c in back.chat], [c["text"] for c in r.chat])
        self.assertEqual(back.timeseries.dtype.names, r.timeseries.dtype.names)
        numpy.testing.assert_allclose(back.timeseries.force_n, r.timeseries.force_n, atol=1e-4)
        self.assertEqual(list(back.timeseries.state), list(r.timeseries.state))
        run = rad.load_run(self.out)
        self.assertEqual([(t.set, t.id) for t in run], [(r.set, r.id)])
        with self.assertRaises(RuntimeError):
            rad.load_trial(os.path.join(self.out, "no_such_set", "t"))

    def test_same_as_the_rad_program(self):
        out = os.path.join(self.out, "cli")
        code = os.system(f"'{os.environ['RAD']}' run '{PAIN}' --trial {self.result.id} --out '{out}' --quiet >/dev/null")
        self.assertEqual(code, 0)
        with open(os.path.join(out, self.result.set, self.result.id, "summary.json")) as f:
            self.assertEqual(self.result.summary, json.load(f))

    def test_set_with_jobs_and_tables(self):
        one = rad.run_set(self.set, jobs=1)
        two = rad.run_set(self.set, jobs=2)
        self.assertEqual([t.summary for t in one.trials], [t.summary for t in two.trials])
        self.assertEqual(one.summary, two.summary)
        self.assertTrue(one.tables and one.tables[0]["header"] and one.tables[0]["rows"])
        self.assertEqual(one.trials[0].summary, self.result.summary)

    def test_the_gil_is_released_while_trials_run(self):
        counted = [0]
        done = threading.Event()

        def count():
            while not done.is_set():
                counted[0] += 1

        t = threading.Thread(target=count)
        t.start()
        rad.run_trial(self.set, seed=5)
        done.set()
        t.join()
        # With the GIL held for the whole trial the counter could not move while it ran.
        self.assertGreater(counted[0], 10000)

    def test_bad_arguments(self):
        with self.assertRaises(KeyError):
            rad.run_trial(self.set, "no_such_trial")
        with self.assertRaises(KeyError):
            rad.run_set(self.set, trial="no_such_trial")
        with self.assertRaises(ValueError):
            rad.run_set(self.set, jobs=0)


class Readme(unittest.TestCase):
    def test_the_example_runs(self):
        with open(os.path.join(SOURCE, "README.md")) as f:
            text = f.read()
        start = text.index("```python\n# PYTHONPATH=build/python")
        code = text[text.index("\n", start) + 1:text.index("```", start + 3)]
        code = code.replace('"scenarios/', '"' + SOURCE + '/scenarios/')
        with tempfile.TemporaryDirectory() as scratch:
            os.environ.setdefault("MPLBACKEND", "Agg")
            cwd = os.getcwd()
            os.chdir(scratch)
            try:
                exec(compile(code, "README.md", "exec"), {})
            finally:
                os.chdir(cwd)
            self.assertGreater(os.path.getsize(os.path.join(scratch, "pain_speed.png")), 1000)


class Nlu(unittest.TestCase):
    def test_parse_is_rasa_shaped(self):
        p = rad.nlu.parse("please stop, that hurts")
        self.assertEqual(p["text"], "please stop, that hurts")
        self.assertIn(p["intent"]["name"], [i["name"] for i in p["intent_ranking"]])
        self.assertTrue(0.0 <= p["intent"]["confidence"] <= 1.0)
        self.assertIsInstance(p["entities"], list)
        bad = rad.nlu.parse("\xff" * 3)
        self.assertIn("intent", bad)


class Controller(unittest.TestCase):
    def test_defaults_and_validation(self):
        c = rad.controller.default_config()
        self.assertEqual(c["force"]["potential_snag_n"], 15)
        self.assertEqual(c["force"]["hazardous_n"], 35)
        v = rad.controller.validate({"force": {"hazardous_n": 40}})
        self.assertEqual(v["force"]["hazardous_n"], 40)
        self.assertEqual(rad.controller.validate("force: {hazardous_n: 30}")["force"]["hazardous_n"], 30)
        with self.assertRaises(rad.ConfigError):
            rad.controller.validate({"force": {"no_such_key": 1}})
        with self.assertRaises(rad.ConfigError):
            rad.controller.validate({"force": {"potential_snag_n": 50}})
        with self.assertRaises(rad.ConfigError):
            rad.controller.validate("force: [unclosed")


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env bash
# rad run --rosbag: each trial's trial.bag opens in `rosbag info` and in Python's rosbag, and
# its messages are the trial's logs: one /joint_states, /rad/wrench_estimate, /tf,
# /rad/controller_state and /rad/person_force/<region> message per row of timeseries.csv, at
# the row's simulated time and with its values; one /rad/events message per event and one
# /rad/chat message per chat line of events.jsonl. Skipped (exit 77, reason printed) when rad was
# built without ROS 1.
# usage: rosbag.sh RAD SCRATCH_DIR
set -euo pipefail
scenario=$(cd "$(dirname "$0")/../../scenarios/paper" && pwd)/human_intervention.yaml
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

code=$(exit_code "$rad" run "$scenario" --max-trials 1 --rosbag --out r --quiet)
if [ "$code" = 2 ] && grep -q "needs rad built with ROS 1" err.txt; then
  echo "SKIP: $(cat err.txt)"
  exit 77
fi
[ "$code" = 0 ] || [ "$code" = 1 ] || { cat err.txt; fail "rad run --rosbag (exit $code)"; }
bag=$(ls r/*/*/trial.bag | head -1)
[ -s "$bag" ] || fail "no trial.bag: $(ls -R r | head -30)"
rosbag info "$bag" >info.txt 2>&1 || { cat info.txt; fail "rosbag info $bag"; }
grep -q "sensor_msgs/JointState" info.txt || fail "rosbag info: $(cat info.txt)"

/usr/bin/python3 - "$bag" <<'PY' || fail "the bag does not match the trial's logs"
import csv, json, os, sys
import rosbag
bag_path = sys.argv[1]
trial = os.path.dirname(bag_path)
rows = list(csv.DictReader(open(os.path.join(trial, "timeseries.csv"))))
lines = [json.loads(l) for l in open(os.path.join(trial, "events.jsonl"))]
events = [l for l in lines if l["type"] != "chat"]
chat = [l for l in lines if l["type"] == "chat"]
by_topic = {}
for topic, msg, stamp in rosbag.Bag(bag_path).read_messages():
    by_topic.setdefault(topic, []).append((stamp.to_sec(), msg))
regions = [k[len("person_"):-len("_force_n")] for k in rows[0] if k.startswith("person_")]
assert regions, rows[0].keys()
for topic in ["/joint_states", "/rad/wrench_estimate", "/tf", "/rad/controller_state"] + \
        ["/rad/person_force/" + r for r in regions]:
    got = len(by_topic.get(topic, []))
    assert got == len(rows), f"{topic}: {got} messages for {len(rows)} rows"
assert len(by_topic["/rad/events"]) == len(events), (len(by_topic["/rad/events"]), len(events))
assert len(by_topic.get("/rad/chat", [])) == len(chat), (len(by_topic.get("/rad/chat", [])), len(chat))
assert len(chat) > 0 and len(events) > 5
for i, row in enumerate(rows):
    t = float(row["time_s"])
    stamp, js = by_topic["/joint_states"][i]
    assert abs(stamp - max(t, 1e-9)) < 1e-3, (i, stamp, t)
    assert js.name[0] == "panda_joint1" and len(js.position) == 7
    _, w = by_topic["/rad/wrench_estimate"][i]
    for axis, key in zip("xyz", ["fx_n", "fy_n", "fz_n"]):
        assert abs(getattr(w.wrench.force, axis) - float(row[key])) < 1e-3, (i, axis, row[key])
    _, s = by_topic["/rad/controller_state"][i]
    state = json.loads(s.data)
    assert state["state"] == row["state"], (i, state["state"], row["state"])
    assert abs(state["force_n"] - float(row["force_n"])) < 1e-3
    for r in regions:
        _, f = by_topic["/rad/person_force/" + r][i]
        assert abs(f.data - float(row[f"person_{r}_force_n"])) < 1e-3, (i, r)
    _, tf = by_topic["/tf"][i]
    assert tf.transforms[0].header.frame_id == "panda_link0"
    q = tf.transforms[0].transform.rotation
    assert abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0) < 1e-6
for (stamp, m), e in zip(by_topic["/rad/events"], events):
    assert json.loads(m.data)["type"] == e["type"], (m.data, e)
    assert abs(stamp - max(e["time_s"], 1e-9)) < 1e-3, (stamp, e["time_s"])
moving = [k for k in range(1, len(rows)) if by_topic["/joint_states"][k][1].position != by_topic["/joint_states"][0][1].position]
assert moving, "the joints never moved in the bag"
print(f"{len(rows)} samples, {len(events)} events, {len(chat)} chat lines in {bag_path}")
PY
echo "rosbag: the bag matches timeseries.csv and events.jsonl"

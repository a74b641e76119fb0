#!/usr/bin/env bash
# rad ros: a session as a live ROS 1 node, against its own ROS master on a free loopback port.
#  1. `rad ros run`: a listener written with rospy gets one message per topic per row of the
#     trial's timeseries.csv (--out), with its values, one /rad/events message per event and the
#     robot's lines on /rad/robot_says; a line too long, one with control characters and an
#     unknown /rad/request are refused on stderr and the trial goes on; the parameters
#     /rad/force_thresholds/* and /rad/state are on the master; every port of the node is on
#     loopback.
#  2. `rad ros chat`: the person is the listener: it asks for help on /rad/person_says, says the
#     jacket is in when the robot waits for it, and answers the snag question on /snag_recovery
#     (the paper's Rasa action): the robot tries once more; when it asks again, "abort" on
#     /rad/request ends the session the safe way.
#  3. No master: a clear error, exit 2, within the master timeout.
#  4. `rosnode kill` and SIGTERM end a session with a safe abort (exit 0).
# Skipped (exit 77, reason printed) when rad was built without ROS 1 or rosmaster/rospy are absent.
# usage: ros_node.sh RAD SCRATCH_DIR
set -euo pipefail
scenario=$(cd "$(dirname "$0")/../../scenarios/paper" && pwd)/human_intervention.yaml
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

code=$(exit_code "$rad" ros run "$scenario" --master http://127.0.0.1:1 --master-timeout 1)
if grep -q "needs rad built with ROS 1" err.txt; then
  echo "SKIP: $(cat err.txt)"
  exit 77
fi
command -v rosmaster >/dev/null || { echo "SKIP: rosmaster not installed (Debian's ros-core)"; exit 77; }
/usr/bin/python3 -c 'import rospy' 2>/dev/null || { echo "SKIP: python3-rospy not installed"; exit 77; }

# 3. No master answers: exit 2 with the reason (the check above asked port 1).
[ "$code" = 2 ] || fail "no master: exit $code, expected 2: $(cat err.txt)"
grep -q "no ROS master answers at http://127.0.0.1:1" err.txt || fail "no master: $(cat err.txt)"

# A master of our own, on loopback, with its logs here: roscore's master alone (`rosmaster
# --core`, what roscore starts first), because roscore's rosout node, a roscpp program, would
# listen on every interface.
export ROS_HOME=$PWD/ros_home ROS_LOG_DIR=$PWD/ros_log ROS_IP=127.0.0.1
unset ROS_HOSTNAME
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
timeout 600 rosmaster --core -p "$port" >roscore.log 2>&1 &
roscore_pid=$!
trap 'kill $roscore_pid 2>/dev/null; wait 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  /usr/bin/python3 -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2>/dev/null && break
  sleep 0.2
done
/usr/bin/python3 -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' ||
  { cat roscore.log; fail "rosmaster did not come up on port $port"; }

# The listener (and, for chat, the person): ROLE RAD_PID TRIAL_DIR.
cat >listener.py <<'PY'
import csv, json, os, sys, time
import rospy
from geometry_msgs.msg import PoseArray, WrenchStamped
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64, String
from tf2_msgs.msg import TFMessage

role, rad_pid, trial = sys.argv[1], int(sys.argv[2]), sys.argv[3]
regions = ["hand", "forearm", "elbow", "upper_arm", "shoulder_torso"]
types = {"/joint_states": JointState, "/rad/wrench_estimate": WrenchStamped,
         "/rad/keypoints": PoseArray, "/tf": TFMessage, "/rad/controller_state": String,
         "/rad/events": String, "/rad/chat": String, "/rad/robot_says": String}
types.update({"/rad/person_force/" + r: Float64 for r in regions})
got = {t: [] for t in types}
rospy.init_node("rad_test_" + role, disable_signals=True)
subs = [rospy.Subscriber(t, ty, lambda m, t=t: got[t].append(m)) for t, ty in types.items()]
say = rospy.Publisher("/rad/person_says", String, queue_size=10)
request = rospy.Publisher("/rad/request", String, queue_size=10)
recover = rospy.Publisher("/snag_recovery", Bool, queue_size=10)

def alive():
    try:
        return os.waitpid(rad_pid, os.WNOHANG) == (0, 0)
    except ChildProcessError:  # not our child: probe it
        try:
            os.kill(rad_pid, 0)
            return True
        except ProcessLookupError:
            return False

deadline = time.time() + 240
while time.time() < deadline and alive() and not (
        say.get_num_connections() and request.get_num_connections() and recover.get_num_connections()):
    time.sleep(0.05)
assert say.get_num_connections(), "rad never subscribed to /rad/person_says"
said = set()
def once(key, pub, msg):
    if key not in said:
        said.add(key)
        pub.publish(msg)

if role == "run":
    say.publish(String(data="x" * 5000))                # too long: refused
    say.publish(String(data="stop\x07now"))             # a control character: refused
    request.publish(String(data="fly_to_the_moon"))    # not a request: ignored
def events():
    return [json.loads(m.data) for m in got["/rad/events"]]

def finished():
    """The session is over and everything it published is here: rad lingers until told."""
    if role == "chat":
        return any(e["type"] == "state_changed" and e["state"] in ("completed", "aborted", "emergency_stopped")
                   for e in events())
    if not os.path.exists(os.path.join(trial, "summary.json")):
        return False
    with open(os.path.join(trial, "timeseries.csv")) as f:
        rows = sum(1 for _ in f) - 1
    sampled = ["/joint_states", "/rad/wrench_estimate", "/tf", "/rad/controller_state"]
    return all(len(got[t]) >= rows for t in sampled + ["/rad/person_force/" + r for r in regions])

while time.time() < deadline and alive() and not finished():
    if role == "chat":
        state = json.loads(got["/rad/controller_state"][-1].data)["state"] if got["/rad/controller_state"] else ""
        if state == "idle":
            once("start", say, String(data="could you help me put my jacket on"))
        elif state == "await_garment":
            once("ready", say, String(data="it's in your gripper now"))
        else:  # the first snag question: the robot tries itself; the next: abort
            asks = [m for m in got["/rad/events"] if '"prompt":"snag' in m.data]
            if len(asks) >= 1:
                once("recover", recover, Bool(data=True))
            if len(asks) >= 2:
                once("abort", request, String(data="abort"))
    time.sleep(0.02)
assert finished(), "rad ros did not finish in time, or its messages did not all arrive"
time.sleep(0.5)  # the last messages in flight on the other topics

events = events()
says = [m.data for m in got["/rad/robot_says"]]
assert says, "no /rad/robot_says"
terminal = [e["state"] for e in events if e["type"] == "state_changed"][-1]
print(f"{role}: {len(got['/joint_states'])} samples, {len(events)} events, {len(says)} robot lines; "
      f"ends {terminal}")
if role == "chat":
    kinds = [e["type"] for e in events]
    asked = [i for i, e in enumerate(events) if e["type"] == "prompt_requested"]
    assert asked, kinds
    answered = [i for i, e in enumerate(events) if e["type"] == "request_received" and e.get("request") == "try_autonomous"]
    assert answered and answered[0] > asked[0], kinds
    assert "recovery_attempt" in kinds[answered[0]:], kinds
    aborted = [e for e in events if e["type"] == "request_received" and e.get("request") == "abort"]
    assert aborted and terminal == "aborted", (terminal, kinds)
    sys.exit(0)

rows = list(csv.DictReader(open(os.path.join(trial, "timeseries.csv"))))
lines = [json.loads(l) for l in open(os.path.join(trial, "events.jsonl"))]
logged = [l for l in lines if l["type"] != "chat"]
robot = [l["text"] for l in lines if l["type"] == "chat" and l["speaker"] == "robot"]
for topic in ["/joint_states", "/rad/wrench_estimate", "/tf", "/rad/controller_state"] + \
        ["/rad/person_force/" + r for r in regions]:
    assert len(got[topic]) == len(rows), f"{topic}: {len(got[topic])} messages for {len(rows)} rows"
assert [e["type"] for e in events] == [e["type"] for e in logged], "events differ from events.jsonl"
assert says == robot, (says, robot)
t0 = got["/joint_states"][0].header.stamp.to_sec()
assert abs(t0 - time.time()) < 600, f"stamps are not wall-clock times: {t0}"
for i, row in enumerate(rows):
    js = got["/joint_states"][i]
    assert abs(js.header.stamp.to_sec() - t0 - float(row["time_s"])) < 1e-3, (i, row["time_s"])
    w = got["/rad/wrench_estimate"][i].wrench.force
    assert abs(w.z - float(row["fz_n"])) < 1e-3, (i, w.z, row["fz_n"])
    state = json.loads(got["/rad/controller_state"][i].data)
    assert state["state"] == row["state"], (i, state, row["state"])
    for r in regions:
        assert abs(got["/rad/person_force/" + r][i].data - float(row[f"person_{r}_force_n"])) < 1e-3
    frames = [(x.header.frame_id, x.child_frame_id) for x in got["/tf"][i].transforms]
    assert frames[0] == ("panda_link0", "panda_link1") and ("panda_link7", "panda_EE") in frames, frames
print(f"run: every message matches {trial}")
PY

# 1. rad ros run, unpaced, waiting for the listener.
# It lingers until the listener has every message (a loaded machine delays rospy), then SIGTERM.
"$rad" ros run "$scenario" --rate 0 --sample-period 0.05 --wait-subscribers 1 --queue 100000 \
  --linger 120 --out r --name rad_under_test >run_out.txt 2>run_err.txt &
rad_pid=$!
# Its two servers (the XML-RPC slave API and TCPROS) are up once it has registered.
for _ in $(seq 200); do
  ss -ltnp 2>/dev/null | grep "pid=$rad_pid," >ports.txt || true
  [ "$(wc -l <ports.txt)" -ge 2 ] && break
  sleep 0.1
done
/usr/bin/python3 listener.py run "$rad_pid" r/human_intervention/trial_01 ||
  { tail -20 run_err.txt; fail "rad ros run: the listener's checks failed"; }
kill -TERM "$rad_pid"
wait "$rad_pid" || fail "rad ros run exit $?: $(tail -5 run_err.txt)"
grep -q "was not passed on: .*long" run_err.txt || fail "a 5,000-byte line was not refused: $(cat run_err.txt)"
grep -q "was not passed on: .*control" run_err.txt || fail "a control character was not refused: $(cat run_err.txt)"
grep -q "ignored a /rad/request: 'fly_to_the_moon'" run_err.txt || fail "unknown request: $(cat run_err.txt)"
grep -q "session over: completed" run_err.txt || fail "the trial did not complete: $(tail -5 run_err.txt)"
# Every server of the node listens on loopback: TCPROS and the XML-RPC slave API.
[ -s ports.txt ] || fail "no listening socket of rad ros seen"
grep -q "127.0.0.1:" ports.txt || fail "no loopback port: $(cat ports.txt)"
if grep -vq "127.0.0.1:" ports.txt; then fail "rad ros listens beyond loopback: $(cat ports.txt)"; fi
/usr/bin/python3 - <<'PY' || fail "the parameters are not on the master"
import rospy
assert rospy.get_param("/rad/force_thresholds/potential_snag_n") == 15.0
assert rospy.get_param("/rad/force_thresholds/hazardous_n") == 35.0
assert rospy.get_param("/rad/state") == "completed", rospy.get_param("/rad/state")
assert rospy.get_param("/rad/snag_detected") is False
PY

# 2. rad ros chat: the listener is the person; 5x real time.
cat >chat.yaml <<'YAML'
set: ros_chat
description: "rad ros chat: a snag two retractions do not free; the robot then asks"
defaults:
  mode: hybrid
  time_limit_s: 400
trials:
  - id: session
    seed: 3
    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: retract, release_probability: 0.1}
YAML
"$rad" ros chat --scenario chat.yaml --rate 5 --wait-subscribers 1 --linger 120 \
  >chat_out.txt 2>chat_err.txt &
rad_pid=$!
/usr/bin/python3 listener.py chat "$rad_pid" "" ||
  { tail -30 chat_out.txt; tail -5 chat_err.txt; fail "rad ros chat: the person's session failed"; }
kill -TERM "$rad_pid"
wait "$rad_pid" || fail "rad ros chat exit $?: $(tail -5 chat_err.txt)"
grep -q "/snag_recovery" chat_out.txt || fail "no /snag_recovery in the transcript: $(tail -30 chat_out.txt)"
# 4. Ended from outside: `rosnode kill` and SIGTERM each end the session the safe way (exit 0).
for how in rosnode sigterm; do
  "$rad" ros chat --rate 5 --name "rad_$how" --linger 0 >"${how}_out.txt" 2>"${how}_err.txt" &
  rad_pid=$!
  for _ in $(seq 100); do
    rosnode list 2>/dev/null | grep -q "^/rad_$how\$" && break
    sleep 0.1
  done
  sleep 1
  if [ "$how" = rosnode ]; then
    rosnode kill "/rad_$how" >/dev/null 2>&1 || fail "rosnode kill /rad_$how"
  else
    kill -TERM "$rad_pid"
  fi
  code=0
  timeout 60 tail --pid="$rad_pid" -f /dev/null || fail "$how: rad ros chat did not end"
  wait "$rad_pid" || code=$?
  [ "$code" = 0 ] || fail "$how: exit $code: $(tail -5 "${how}_err.txt")"
  grep -q "session over: aborted" "${how}_err.txt" || fail "$how: $(tail -5 "${how}_err.txt")"
done
grep -q "shut down or lost its master" rosnode_err.txt || fail "rosnode kill: $(cat rosnode_err.txt)"
echo "ros_node: rad ros run and rad ros chat over a live ROS master"

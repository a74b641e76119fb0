# Safety and liveness properties of the dressing controller, checked at every control tick while
# it runs (online) and over every trial's logs afterwards (rad verify). Each formula must hold at
# every frame; the logic, the signals and how to add a property: controller/verification.md.
# `source` names what each property encodes: a passage of the study (by the paper's section
# titles) or a clause of ISO/TS 15066.
constants:
  abort_home_within_s: 30.0     # an abort has this long to bring the arm home [s]
  home_tolerance_m: 0.02        # "at home": the end effector this close to its home position [m]
  transient_allowance_s: 0.5    # a region may exceed its quasi-static limit this long [s]: how long a
                                # transient contact lasts is our choice, not the standard's

properties:
  - name: pause_on_hazardous_force
    source: "Paper, Garment Snagging Control Strategy, step 1: above 35 N the robot pauses the dressing."
    on_violation: record
    holds: >-
      strategy != none and band == hazardous and not previously band == hazardous
      implies state not in {aligning, dressing, reapproaching}

  - name: no_advance_while_hazardous
    source: "Paper, Garment Snagging Control Strategy: the dressing resumes only once the snag is resolved (every mode but the baseline)."
    on_violation: record
    holds: >-
      strategy != none and band == hazardous implies path_progress_m <= prev(path_progress_m)

  - name: compliance_only_in_snag_pause
    source: "Paper, Garment Snagging Control Strategy, steps 2-3: compliance mode is the paused robot yielding while the snag is freed."
    on_violation: record
    holds: >-
      compliant implies state in {snag_prompt, snag_assisting, snag_follow_up, recovery_compliance}

  - name: abort_reaches_home
    source: "Paper, Garment Snagging Control Strategy, step 4 (task abortion): the robot returns to its home position."
    on_violation: record
    holds: >-
      (state == aborted implies home_distance_m <= home_tolerance_m)
      and not ((home_distance_m > home_tolerance_m and state != emergency_stopped)
               since[abort_home_within_s, inf] abort_started)

  - name: still_after_emergency_stop
    source: "Paper, Baseline Scenario: the emergency stop terminates the dressing sequence; nothing moves the arm after it."
    on_violation: record
    holds: >-
      once state == emergency_stopped
      implies (state == emergency_stopped and command_torque_nm == 0)

  - name: no_speed_rise_after_pain
    source: "Paper, User Feedback Integration and System Response (pain): after a report of discomfort the robot slows and asks; it never speeds up unless the person says the speed is fine."
    on_violation: record
    holds: >-
      speed_factor > prev(speed_factor)
      implies not ((not heard_speed_ok) since (heard_report_pain or heard_more_gentle))

  - name: recovery_gives_up_in_time
    source: "Paper, Autonomous Recovery Trials: a snag that persists beyond the 40 s timeout aborts the task."
    on_violation: record
    # The clock starts at the escalation, or again when the person asks the robot to try itself.
    holds: >-
      not (recovering
           and ((not snag_resolved and not acted_try_autonomous)
                since[recovery_timeout_s + control_period_s, inf]
                (snag_escalated or acted_try_autonomous)))

  - name: person_force_within_limits
    source: "ISO/TS 15066:2016, Annex A: no body region above its quasi-static contact limit (Table A.2) for longer than a transient contact would last."
    on_violation: stop
    holds: >-
      not historically[0, transient_allowance_s] person_hand_force_n > hand_limit_n
      and not historically[0, transient_allowance_s] person_forearm_force_n > forearm_limit_n
      and not historically[0, transient_allowance_s] person_elbow_force_n > elbow_limit_n
      and not historically[0, transient_allowance_s] person_upper_arm_force_n > upper_arm_limit_n
      and not historically[0, transient_allowance_s]
              person_shoulder_torso_force_n > shoulder_torso_limit_n

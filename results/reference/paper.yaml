# The paper's published figures (Tables 2, 4, 5, 6 and 7), typed in from the paper, and the rule a
# replay is judged by for each. Keys mirror summary.json (plus first_snag for Table 2), so each
# figure here names the figure it is compared with.
#
# A figure is a mapping with:
#   paper: the published value: a number, a [min, max] range, or a word
#   rule:  exact - the replay's value must equal `paper` (counts and outcomes the protocol fixes:
#                  scheduled snags, the participant's choices, pauses the procedure implies)
#          band  - the replay's value, or both ends of its [min, max], must lie in `band`
#                  (forces, times and counts that come out of the physics, not the protocol)
#   band:  [lo, hi], inclusive, same unit as `paper` (rule band only)
#   why:   one line on where the band comes from
#   origin: protocol - the scenario or the configuration fixes the figure: the scheduled snags
#                      and how each is built (so whether it stays potential or escalates), the
#                      participant's scripted answers and configured reaction and fixing times,
#                      the configured timeouts, the band that defines a potential snag, the
#                      scheduled pain reports. A replay matching it shows the protocol was run,
#                      not that the simulation reproduces the paper.
#           measured - the figure comes out of the simulation: peak forces the physics and the
#                      controller's stop produce, times set by the robot's motion, retraction
#                      cycles that fit in a timeout, what the participant feels.
source: "Rafiq et al., hazard-driven control strategies for robot-assisted dressing (experiments section)"

human_intervention:  # Table 4
  trials: {paper: 12, rule: exact, origin: protocol}
  snags: {paper: 75, rule: exact, origin: protocol}
  potential_snags: {paper: 44, rule: exact, origin: protocol}
  escalated_snags: {paper: 31, rule: exact, origin: protocol}
  escalated_resolved: {paper: 25, rule: exact, origin: protocol}
  aborts: {paper: 6, rule: exact, origin: protocol}
  potential_force_n:
    origin: protocol
    paper: [15.01, 25.77]
    rule: band
    band: [15.0, 35.0]
    why: "a potential snag peaks, by definition, between the two thresholds"
  potential_time_s:
    origin: measured
    paper: [0.01, 6.24]
    rule: band
    band: [0.0, 10.0]
    why: "light snags slip free within seconds; the paper's longest plus a margin"
  resolved_force_n:
    origin: measured
    paper: [25.78, 36.21]
    rule: band
    band: [25.0, 45.0]
    why: "peaks just above 35 N: the robot stops within a few ms of the crossing"
  resolved_time_s:
    origin: protocol
    paper: [0.02, 15.99]
    rule: band
    band: [0.0, 25.0]
    why: "reaction delay plus fixing time of the participant"
  aborted_force_n:
    origin: measured
    paper: [30.01, 36.15]
    rule: band
    band: [25.0, 45.0]
    why: "as for resolved snags: the stop bounds the peak"
  aborted_time_s:
    origin: protocol
    paper: [28.77, 39.38]
    rule: band
    band: [20.0, 50.0]
    why: "the participant tries for about half a minute before asking to abort"
  mean_recovery_s:
    origin: protocol
    paper: 6.98
    rule: band
    band: [2.0, 15.0]
    why: "a few seconds to answer plus a few to free the fabric"

autonomous_recovery:  # Table 5
  trials: {paper: 9, rule: exact, origin: protocol}
  snags: {paper: 39, rule: exact, origin: protocol}
  potential_resolved: {paper: 16, rule: exact, origin: protocol}
  escalated_snags: {paper: 23, rule: exact, origin: protocol}
  escalated_resolved: {paper: 20, rule: exact, origin: protocol}
  timeouts: {paper: 3, rule: exact, origin: protocol}
  attempts:
    origin: measured
    paper: 35
    rule: band
    band: [23, 70]
    why: "at least one attempt per escalated snag; a timeout allows several"
  resolved_attempts:
    origin: protocol
    paper: 21
    rule: band
    band: [20, 40]
    why: "one attempt per resolved snag at least"
  timeout_attempts:
    origin: measured
    paper: 14
    rule: band
    band: [3, 30]
    why: "the 40 s timeout leaves room for a handful of cycles per snag"
  potential_force_n:
    origin: protocol
    paper: [15.01, 15.77]
    rule: band
    band: [15.0, 35.0]
    why: "between the two thresholds by definition"
  potential_time_s:
    origin: measured
    paper: [2.41, 5.39]
    rule: band
    band: [0.0, 10.0]
    why: "light snags slip free within seconds"
  resolved_force_n:
    origin: measured
    paper: [16.15, 35.62]
    rule: band
    band: [15.0, 45.0]
    why: "peaks just above 35 N"
  resolved_time_s:
    origin: measured
    paper: [0.29, 18.10]
    rule: band
    band: [0.0, 40.0]
    why: "resolved before the 40 s timeout"
  timeout_force_n:
    origin: measured
    paper: [35.01, 35.86]
    rule: band
    band: [35.0, 45.0]
    why: "hazardous, stopped within ms of each crossing"
  timeout_time_s:
    origin: protocol
    paper: [14.77, 40.79]
    rule: band
    band: [10.0, 45.0]
    why: "the timeout is 40 s after the escalation"
  mean_recovery_s:
    origin: measured
    paper: 7.42
    rule: band
    band: [2.0, 20.0]
    why: "hold, compliance, retraction and re-approach take several seconds"

pain:  # Table 6
  trials:
    - trajectory_hri_pauses: {paper: 3, rule: exact, origin: protocol}
      pain_hri_pauses: {paper: 1, rule: exact, origin: protocol}
      speed_check_hri_pauses: {paper: 2, rule: exact, origin: protocol}
      waypoint_reached: {paper: LELB, rule: exact, origin: protocol}
      status: {paper: aborted, rule: exact, origin: protocol}
    - trajectory_hri_pauses: {paper: 3, rule: exact, origin: protocol}
      pain_hri_pauses: {paper: 1, rule: exact, origin: protocol}
      speed_check_hri_pauses: {paper: 2, rule: exact, origin: protocol}
      waypoint_reached: {paper: LELB, rule: exact, origin: protocol}
      status: {paper: aborted, rule: exact, origin: protocol}
    - trajectory_hri_pauses: {paper: 4, rule: exact, origin: protocol}
      pain_hri_pauses: {paper: 2, rule: exact, origin: protocol}
      speed_check_hri_pauses: {paper: 2, rule: exact, origin: protocol}
      waypoint_reached: {paper: LSHO, rule: exact, origin: protocol}
      status: {paper: completed, rule: exact, origin: protocol}

baseline:  # Table 7
  trials:
    - escalated_snags: {paper: 21, rule: exact, origin: protocol}
      force_n: {paper: [45.04, 60.30], rule: band, band: [35.0, 70.0], why: "above 35 N, below what a participant bears", origin: measured}
      outcome: {paper: emergency_stop, rule: exact, origin: measured}
    - escalated_snags: {paper: 19, rule: exact, origin: protocol}
      force_n: {paper: [40.63, 54.30], rule: band, band: [35.0, 70.0], why: "above 35 N, below what a participant bears", origin: measured}
      outcome: {paper: emergency_stop, rule: exact, origin: measured}
    - escalated_snags: {paper: 21, rule: exact, origin: protocol}
      force_n: {paper: [48.19, 59.19], rule: band, band: [35.0, 70.0], why: "above 35 N, below what a participant bears", origin: measured}
      outcome: {paper: emergency_stop, rule: exact, origin: measured}

first_snag:  # Table 2 and the log beside it: intervals of the first escalated, assisted snag
  pause_after_escalation_s:
    origin: measured
    paper: 0.0047
    rule: band
    band: [0.0, 0.05]
    why: "the stop follows the crossing within a few control periods"
  compliance_after_pause_s:
    origin: protocol
    paper: 0.4149
    rule: band
    band: [0.2, 0.8]
    why: "the robot holds stiff briefly before yielding"
  prompt_after_compliance_s:
    origin: protocol
    paper: 0.0
    rule: band
    band: [0.0, 0.05]
    why: "the prompt goes out as compliance starts"
  resumed_after_confirmation_s:
    origin: measured
    paper: 0.0073
    rule: band
    band: [0.0, 0.05]
    why: "the motion resumes as soon as the reply is acted on"
  recovery_s:
    origin: protocol
    paper: 3.0211
    rule: band
    band: [0.5, 16.0]
    why: "within the spread of human-assisted recoveries in Table 4"
  resolved_force_n:
    origin: measured
    paper: 1.78
    rule: band
    band: [0.0, 15.0]
    why: "resolved means back in the normal band"

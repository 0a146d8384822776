# A batch of per-period records of a lock-stepped run for run_scenario (--nodes nodelets),
# gathered in the nodes' own process by omni_gait/RecorderNodelet from the messages that sim_node
# and gait_node exchange there, so that no per-period message has to cross TCP. Each series keeps
# its own stamps (the header stamps of the messages it comes from), in the order they were
# published; a batch is sent every 50 control periods, when sim_node's ~fall_reason changes, and
# when sim_node holds (~holding), and holds every record published before that.
uint32 holding                # sim_node holds at this control period after this batch; 0: no hold
time[] gt_stamp               # /sim_node/ground_truth
float64[] gt_pose             # 7 per stamp: position x y z, orientation x y z w [m, 1]
time[] state_stamp            # /gait_node/state
float64[] state_tau           # its tau [rad]
uint8[] state_motion          # its motion_state
string[] measured_names       # /joint_states' names (of the batch's last message)
time[] measured_stamp
float64[] measured_position   # len(measured_names) per stamp [rad]
string[] target_names         # /joint_targets' names (of the batch's last message)
time[] target_stamp
float64[] target_position     # len(target_names) per stamp [rad]
string[] fall_reason          # /sim_node/fall_reason messages since the last batch
time[] fall_reason_stamp      # the ground truth's stamp when each arrived

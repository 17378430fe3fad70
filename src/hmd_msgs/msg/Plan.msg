# A complete plan from start to goal.
Header header
string scene
string planner            # "diffuser", "hd" or "hmd"
uint32 state_dim          # D_s
uint32 action_dim         # D_a
PlanLevel[] levels        # every level that was sampled, coarse -> fine (last one is dense)
uint32 dense_length       # T: number of dense states
float32[] dense_states    # T x D_s, contiguous at stride 1, first = start, last = goal
float32[] actions         # (T - 1) x D_a, inferred actions between consecutive dense states
float64 planning_time     # seconds spent in the planner for this plan

# Progress of a Progressive Trajectory Extension run (hmd_pte pte_node, ~progress).

std_msgs/Header header
string strategy           # "linear" or "exponential"
uint32 round              # round in progress (1-based); equals rounds once the run is done
uint32 rounds             # rounds the run will produce
bool resumed              # this round was already complete on disk and was loaded, not recomputed
uint64 accepted           # stitched trajectories kept so far in this round
uint64 attempted          # stitches tried so far in this round (accepted + rejected)
uint64 transitions        # transitions in the kept trajectories of this round
uint64 target             # this round's budget: stitches, or transitions when budget_is_transitions
bool budget_is_transitions
float64 stitches_per_second
float64 eta_seconds       # estimated time to the end of this round
float64 mean_length       # mean length of this round's kept trajectories
float64 coverage          # start-goal coverage of the finished round (0..1); 0 while it runs
bool done                 # the whole run has finished
string message            # the last round's report, or the error that stopped the run

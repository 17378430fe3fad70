# One level of a multiscale plan. Level 1 is dense (stride 1); higher levels are coarser.
uint32 level              # 1 = finest
uint32 stride             # environment steps between consecutive states of this level
uint32 length             # number of states N at this level
uint32 state_dim          # D_s
float32[] states          # N x D_s, row-major, unnormalised

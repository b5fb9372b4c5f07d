gw_add_stage(relmotion)

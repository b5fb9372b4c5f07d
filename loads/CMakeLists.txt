gw_add_stage(loads)

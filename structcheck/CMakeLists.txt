gw_add_stage(structcheck)

gw_add_stage(deckflow)

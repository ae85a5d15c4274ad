# liggghts_plugins: to be filled in

# coupling/field: to be filled in

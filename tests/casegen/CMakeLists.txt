# tests/casegen: to be filled in

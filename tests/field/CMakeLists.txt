# tests/field: to be filled in

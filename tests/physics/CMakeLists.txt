# tests/physics: to be filled in

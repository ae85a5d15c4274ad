/* LD_PRELOAD shim for tests/plugins/cfd_frozen_checks.py `corrupt_file`: rand() always returns 1,
   so that LIGGGHTS-PUBLIC 3.8's error functions always take the branch that prints their
   "Tip of the day" (rand() % 10 + 1 == 2), whose text is a freed buffer. With the shim the stock
   `liggghts` shows that line on every error; erodem must not (liggghts_plugins/
   error_without_tips.cpp). Nothing else in an erodem run of that test calls rand(). */
int rand(void) { return 1; }

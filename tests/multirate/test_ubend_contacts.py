"""ctest's run of check_ubend_contacts.py: 2,000 random ballistic trajectories near the generated
U-bend wall, fixed path against fix multirate, no contact above the overlap threshold missed (the
full 1e5 by hand: docs/multirate.md "Missed contacts")."""
import os
import unittest

import check_ubend_contacts as check
from require import require_programs, require_tools


class UbendContacts(unittest.TestCase):
    def test_no_contact_missed(self):
        require_tools("erodem", "erodem-case")
        require_programs("blockMesh")
        b = os.environ["ERODEM_BIN"]
        failures = check.run_check(check.parse(
            ["--erodem", os.path.join(b, "erodem"), "--case-tool", os.path.join(b, "erodem-case"),
             "--count", "2000"]))
        self.assertEqual(failures, [])


if __name__ == "__main__":
    unittest.main()

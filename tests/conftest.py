"""Suite-wide configuration: hypothesis profiles. ``ci`` (the default) draws the same examples on every run, so a
clean-clone CI run is reproducible; ``HYPOTHESIS_PROFILE=long`` explores 2,000 random examples per test (it found
this stop's two property failures: an FM above 1 from a test strategy's negative drag, and a 0/0 in BEMT)."""

import os

from hypothesis import settings

settings.register_profile("ci", max_examples=100, deadline=None, derandomize=True)
settings.register_profile("long", max_examples=2000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

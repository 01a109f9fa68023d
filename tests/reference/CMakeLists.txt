# The Embree ground-truth renderer (lc_reference) and its own tests.
# (Filled in by the reference-renderer work.)

# Broken on purpose (no document at all); see README.md.

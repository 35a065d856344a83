# Mechanisms: one .cpp each (see README).

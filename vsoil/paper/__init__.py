"""This paper's claims table (Hildebrand et al. 2008): verdicts from the datasets."""

"""The study layer: config loading and validation, sites, soil tests and the case-level stages.

A validated case goes in; the physics modules are called with arrays and small dataclasses; datasets
(:mod:`vsoil.io.datasets`) come out. Nothing in the physics layer imports this package.
"""

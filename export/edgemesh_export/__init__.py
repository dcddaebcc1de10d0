"""Training side of edgemesh: body-model bake, synthetic world, model, training, export.

This is the only package that imports torch (and only in the modules that need it).
"""

"""Training of the multimodal mesh model: YAML config, shard dataset, two-phase loop (``loop.train``)."""

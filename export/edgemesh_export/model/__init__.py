"""The multimodal mesh recovery model (thesis chapter 4): see ``network.MultimodalHMR``."""

from .config import ModelConfig
from .sizes import SIZES, model_config

__all__ = ["ModelConfig", "SIZES", "model_config"]

"""The product's version: Cargo.toml's, written here by `cargo xtask md` (do not edit)."""

__version__ = "0.1.0"

"""symtop-gen runtime (placeholder while the backbone is assembled)."""

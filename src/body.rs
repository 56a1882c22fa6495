//! The towed body's equilibrium (physics.md Sec. 4).

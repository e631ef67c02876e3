// Deck entry point (wired up as the shell lands).

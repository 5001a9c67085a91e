"""`python -m fleet ...` is the `fleet` command (handy in a venv without the console script)."""

from fleet.cli import run

if __name__ == "__main__":
    run()

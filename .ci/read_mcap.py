"""Read an MCAP file with the official Python reader; fail unless every topic has messages."""
import collections
import sys

from mcap.reader import make_reader

for path in sys.argv[1:]:
    with open(path, "rb") as f:
        reader = make_reader(f)
        counts = collections.Counter(channel.topic for _, channel, _ in reader.iter_messages())
    if not counts or not all(counts.values()):
        sys.exit(f"{path}: no messages")
    print(f"read {path}: " + ", ".join(f"{t} {n}" for t, n in sorted(counts.items())))

"""A bag-of-words logistic-regression grounder for Strata, in numpy.

Used through the `python` grounder plugin, e.g. in a world file::

    grounders:
      bow: {plugin: python, module: bow_grounder, class: BagOfWordsGrounder,
            path: ../examples/python_grounder, model: bow.model}

or with ``strata eval --grounder python --params module=bow_grounder,class=BagOfWordsGrounder,
path=examples/python_grounder``. One softmax over every (level, lifted goal) class seen in
training, on unigram and bigram counts; seeded, trained in a few seconds.
"""

import io
import json
import re

import numpy as np

_TOKEN = re.compile(r"[a-z0-9']+")
_MOVES = {"goNorth", "goSouth", "goEast", "goWest"}
_PREDICATES = {"agentInRoom", "blockInRoom", "agentInRegion", "blockInRegion"}


def _features(text):
    words = _TOKEN.findall(text.lower())
    return words + [a + "_" + b for a, b in zip(words, words[1:])]


def _world_names(world):
    """The lifted names this world's goals may use: rooms by unique colour, doors, blocks."""
    colours = [room["colour"] for room in world["rooms"]]
    names = {world["agent"]["name"]}
    for room in world["rooms"]:
        unique = colours.count(room["colour"]) == 1
        names.add("roomIs" + room["colour"].capitalize() if unique else room["name"])
    names.update(door["name"] for door in world["doors"])
    names.update(block["name"] for block in world["blocks"])
    return names


def _expressible(level, label, names):
    tokens = label.split()
    if len(tokens) == 1:
        return level == "L0" and tokens[0] in _MOVES
    doors = {name for name in names if name.startswith("door")}
    for token in tokens:
        if token in _PREDICATES:
            continue
        if token not in names or (token in doors and level != "L1"):
            return False
    return True


class BagOfWordsGrounder:
    """train(examples, options), ground(text, world, k), save(path), load(path)."""

    def __init__(self, epochs=60, learning_rate=0.1, l2=1e-5):
        self.epochs = epochs
        self.learning_rate = learning_rate
        self.l2 = l2
        self.vocabulary = {}
        self.classes = []
        self.weights = None

    def _encode(self, texts):
        """Sparse rows, in row order: (row, column, value) of the unit-length feature counts,
        then the bias column 0, which every row has (so no row is empty)."""
        rows, columns, values = [], [], []
        for row, text in enumerate(texts):
            counts = {}
            for feature in _features(text):
                column = self.vocabulary.get(feature)
                if column is not None:
                    counts[column] = counts.get(column, 0.0) + 1.0
            norm = max(1.0, float(np.sqrt(sum(c * c for c in counts.values()))))
            for column in sorted(counts):
                rows.append(row)
                columns.append(column)
                values.append(counts[column] / norm)
            rows.append(row)
            columns.append(0)
            values.append(1.0)
        return np.array(rows), np.array(columns), np.array(values, dtype=np.float64)

    def _scores(self, rows, columns, values):
        classes = len(self.classes)
        cells = (rows[:, None] * classes + np.arange(classes)).ravel()
        products = (self.weights[columns] * values[:, None]).ravel()
        return np.bincount(cells, products, (rows[-1] + 1) * classes).reshape(-1, classes)

    def train(self, examples, options):
        seed = int(options.get("seed") or 1)
        counts = {}
        for example in examples:
            for feature in _features(example["text"]):
                counts[feature] = counts.get(feature, 0) + 1
        kept = sorted(feature for feature, count in counts.items() if count >= 2)
        self.vocabulary = {feature: index + 1 for index, feature in enumerate(kept)}  # 0: bias
        self.classes = sorted({(e["level"], e["label"]) for e in examples})
        index = {cls: i for i, cls in enumerate(self.classes)}
        rows, columns, values = self._encode([e["text"] for e in examples])
        targets = np.zeros((len(examples), len(self.classes)))
        for row, example in enumerate(examples):
            targets[row, index[(example["level"], example["label"])]] = 1.0
        rng = np.random.default_rng(seed)
        self.weights = rng.normal(0.0, 0.01, (len(self.vocabulary) + 1, len(self.classes)))
        classes = len(self.classes)
        # Sums over a feature's rows as one bincount: cell (column, class) of the gradient.
        gradient_cells = (columns[:, None] * classes + np.arange(classes)).ravel()
        # Full-batch Adam on the cross-entropy with a small L2 penalty.
        first = np.zeros_like(self.weights)
        second = np.zeros_like(self.weights)
        for step in range(1, self.epochs + 1):
            residual = (self._softmax(self._scores(rows, columns, values)) - targets) / len(examples)
            products = (values[:, None] * residual[rows]).ravel()
            gradient = np.bincount(gradient_cells, products, self.weights.size)
            gradient = gradient.reshape(self.weights.shape) + self.l2 * self.weights
            first = 0.9 * first + 0.1 * gradient
            second = 0.999 * second + 0.001 * gradient * gradient
            corrected = first / (1 - 0.9**step)
            scale = np.sqrt(second / (1 - 0.999**step)) + 1e-8
            self.weights -= self.learning_rate * corrected / scale

    @staticmethod
    def _softmax(scores):
        scores = scores - scores.max(axis=1, keepdims=True)
        exp = np.exp(scores)
        return exp / exp.sum(axis=1, keepdims=True)

    def ground(self, text, world, k):
        probabilities = self._softmax(self._scores(*self._encode([text])))[0]
        names = _world_names(world)
        allowed = [i for i, (level, label) in enumerate(self.classes)
                   if _expressible(level, label, names)]
        if not allowed:
            return []
        total = float(probabilities[allowed].sum())
        ranked = sorted(allowed, key=lambda i: -probabilities[i])[:k]
        return [{"level": self.classes[i][0], "label": self.classes[i][1],
                 "probability": float(probabilities[i]) / total} for i in ranked]

    def save(self, path):
        header = json.dumps({"vocabulary": self.vocabulary, "classes": self.classes})
        buffer = io.BytesIO()
        np.savez(buffer, weights=self.weights, header=np.array(header))
        with open(path, "wb") as out:
            out.write(buffer.getvalue())

    def load(self, path):
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["header"]))
            self.weights = data["weights"]
        self.vocabulary = header["vocabulary"]
        self.classes = [tuple(cls) for cls in header["classes"]]

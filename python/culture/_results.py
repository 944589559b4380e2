"""culture.Results: a study's results store as pandas DataFrames, one per table, with the
columns' names and SI units from the store's schema."""

from __future__ import annotations

import io
import os
from typing import Union

from . import _culture


class Results:
    """The results store of a study (`culture study ... --out DIR`, or culture.study()).

        r = culture.Results("out/")
        r.kind, r.params, r.tables          # "random", {"seed": "1", ...}, ["budgets", ...]
        df = r["budgets"]                   # a pandas DataFrame
        df.attrs["units"]                   # {"x": "m", ...}: the SI unit of each quantity
        r.digest                            # as `culture export-results DIR --digest`

    A table's columns read as `culture export-results --csv` writes them: fixed-point columns
    as floats in their SI unit, indices into a list parameter (strategies) as their names (a
    pandas Categorical), hashes as 16 hex digits, counts as integers. A column with a
    special value keeps it (budget -1 is "unlimited"): ``df.attrs["special"]`` names it.
    Only units whose rows are all committed are read.
    """

    def __init__(self, path: Union[str, os.PathLike]):
        self._store = _culture.open_results(os.fspath(path))

    @property
    def kind(self) -> str:
        """The study kind ("random", "culture", "tournament", "sim")."""
        return self._store.kind

    @property
    def params(self) -> dict[str, str]:
        """Every parameter of the run, as the store records it."""
        return self._store.params

    @property
    def tables(self) -> list[str]:
        """The row tables of the study, in declaration order."""
        return self._store.tables

    @property
    def digest(self) -> str:
        """The content digest (16 hex digits): equal for runs that computed the same results,
        whatever their threads, shards or interruptions."""
        return self._store.digest()

    @property
    def units_done(self) -> list[int]:
        """The units (trials) whose rows are committed."""
        return self._store.done_units()

    def fact(self, key: str):
        """A fact of the run that is not a parameter (timings, culture name), or None."""
        return self._store.fact(key)

    def schema(self, table: str):
        """What each column of a table means: a DataFrame with one row per column (name, key,
        type, unit, decimals, list, special, special_label)."""
        import pandas
        return pandas.DataFrame(self._store.schema(table))

    def table(self, table: str):
        """A table as a pandas DataFrame (see the class's help for the column types)."""
        import numpy
        import pandas
        schema = self._store.schema(table)
        raw = self._store.columns(table)
        data, units, special = {}, {}, {}
        for column, values in zip(schema, raw):
            name = column["name"]
            if column["type"] == "fixed":
                data[name] = values / 10.0 ** column["decimals"]
                if column["unit"]:
                    units[name] = column["unit"]
            elif column["type"] == "index":
                names = [n for n in self.params.get(column["list"], "").split(",") if n]
                data[name] = pandas.Categorical.from_codes(values, categories=names)
            elif column["type"] == "hash":
                data[name] = [f"{v:016x}" for v in values.view(numpy.uint64)]
            else:
                data[name] = values
            if column["special"] is not None:
                special[name] = (column["special"], column["special_label"])
        frame = pandas.DataFrame(data)
        frame.attrs["units"] = units
        frame.attrs["special"] = special
        frame.attrs["keys"] = [c["name"] for c in schema if c["key"]]
        return frame

    def __getitem__(self, table: str):
        return self.table(table)

    def frames(self) -> dict:
        """Every table as a DataFrame, by name."""
        return {name: self.table(name) for name in self.tables}

    def report(self) -> dict:
        """The derived tables of `culture report` as pandas DataFrames, by name: the numbers its
        figures are drawn from (data/NAME.csv of the report folder), computed by the same code.
        By kind: random: curves (per strategy, budget and metric: n, mean and the 99% interval
        low..high), privacy (the privacy-cost ECDF); culture: those and audit (per strategy,
        budget and argument); tournament: matrix (per metric, proponent and opponent
        strategy); sim: boat_metrics, summary, paired_tests, trials, step_limit, compare_path,
        compare_meta, privacy. Empty for a store without a finished unit."""
        import pandas
        return {name: pandas.read_csv(io.StringIO(text), keep_default_na=False,
                                      na_values=[""])
                for name, text in self._store.report_tables()}

    def report_csv(self) -> dict[str, str]:
        """The same tables as CSV text, by name: the files `culture report` writes, byte for
        byte."""
        return dict(self._store.report_tables())

    def __repr__(self) -> str:
        return (f"<Results {self.kind}: {len(self.units_done)} units, tables "
                f"{', '.join(self.tables)}>")

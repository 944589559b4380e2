// culture._culture.open_results: a study's results store, read-only, as its schema describes it.
// Columns come out raw (the stored 64-bit integers, checked by the store against their meanings)
// with each column's meaning beside them; culture/_results.py turns them into DataFrames (SI
// values for fixed-point columns, names for indices), as `culture export-results` writes CSV.

#include "bindings.h"
#include "culture/results/export.h"
#include "culture/results/store.h"
#include "culture/sim/report_kinds.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace culture::python {

namespace {

using results::Column;
using results::ColumnType;
using results::Store;

py::dict column_dict(const Column& c, bool key) {
    py::dict out;
    out["name"] = c.name;
    out["key"] = key;
    out["type"] = results::column_type_name(c.type);
    out["min"] = c.min;
    out["max"] = c.max;
    out["decimals"] = c.decimals;
    out["unit"] = c.unit;
    out["list"] = c.list;
    out["special"] = c.special;
    out["special_label"] = c.special_label;
    return out;
}

const results::TableSchema& schema_of(const Store& store, const std::string& table) {
    const results::TableSchema* schema = store.info().table(table);
    if (schema == nullptr) {
        std::vector<std::string> names;
        for (const results::TableSchema& t : store.info().tables) {
            names.push_back(t.name);
        }
        throw py::key_error(fmt::format("no table '{}' in {} (tables: {})", table,
                                        store.path().string(), results::join(names)));
    }
    return *schema;
}

// Every row of a table, column by column (int64 arrays in column order).
py::list columns(const Store& store, const std::string& table) {
    const results::TableSchema& schema = schema_of(store, table);
    std::vector<std::vector<std::int64_t>> cells(schema.width());
    {
        py::gil_scoped_release unlocked;
        store.for_each_row(table, [&](const results::RowView& row) {
            for (std::size_t c = 0; c < cells.size(); ++c) {
                cells[c].push_back(row.cells()[c]);
            }
        });
    }
    py::list out;
    for (std::vector<std::int64_t>& column : cells) {
        out.append(
            py::array_t<std::int64_t>(static_cast<py::ssize_t>(column.size()), column.data()));
    }
    return out;
}

} // namespace

void bind_results(py::module_& m) {
    py::register_exception<results::StoreError>(m, "StoreError", PyExc_OSError);
    py::class_<Store>(m, "Store", "A study's results store, open read-only.")
        .def_property_readonly("kind", [](const Store& s) { return s.info().kind; })
        .def_property_readonly("path", [](const Store& s) { return s.path(); })
        .def_property_readonly("params",
                               [](const Store& s) {
                                   py::dict out;
                                   for (const results::Param& p : s.info().params) {
                                       out[py::str(p.name)] = p.value;
                                   }
                                   return out;
                               })
        .def_property_readonly("tables",
                               [](const Store& s) {
                                   std::vector<std::string> names;
                                   for (const results::TableSchema& t : s.info().tables) {
                                       names.push_back(t.name);
                                   }
                                   return names;
                               })
        .def(
            "schema",
            [](const Store& s, const std::string& table) {
                const results::TableSchema& schema = schema_of(s, table);
                py::list out;
                for (const Column& c : schema.keys) {
                    out.append(column_dict(c, true));
                }
                for (const Column& c : schema.values) {
                    out.append(column_dict(c, false));
                }
                return out;
            },
            py::arg("table"))
        .def("columns", &columns, py::arg("table"))
        .def("fact", &Store::fact, py::arg("key"))
        .def(
            "report_tables",
            [](const Store& s) {
                std::vector<std::pair<std::string, std::string>> out;
                {
                    py::gil_scoped_release unlocked;
                    for (const results::DataTable& t : sim::report_tables(s)) {
                        out.emplace_back(t.name, results::csv_text(t.header, t.rows));
                    }
                }
                return out;
            },
            "The derived tables of `culture report` (its data/NAME.csv files, the same text), "
            "as (name, CSV text) pairs, by the same code.")
        .def("done_units", &Store::done_units)
        .def(
            "digest", [](const Store& s) { return fmt::format("{:016x}", s.content_digest()); },
            "The content digest, as `culture export-results DIR --digest` prints it.");
    m.def(
        "open_results",
        [](const std::filesystem::path& path) {
            py::gil_scoped_release unlocked;
            return Store::open(path);
        },
        py::arg("path"), "Opens a study's results store (its folder or results.sqlite).");
}

} // namespace culture::python

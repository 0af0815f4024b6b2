//! Data files as gnuplot reads them: whitespace-separated columns, `#` comments, one blank line
//! between blocks (a break in a curve; the next iso line of a surface), two blank lines between
//! `index` blocks; `using` columns and `($2*2)` expressions, `every`, missing values (`?`,
//! `NaN`) that break a line.

use crate::error::{Error, Location, Result};
use crate::expr::Compiled;

/// One data line: its 1-based line number and its fields.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Line number in the file.
    pub line: usize,
    /// The whitespace-separated fields.
    pub fields: Vec<String>,
}

/// A data file: index blocks of blocks of rows.
#[derive(Debug, Clone, PartialEq)]
pub struct DataFile {
    /// The name messages use.
    pub source: String,
    /// `indexes[i][b]` is block `b` of index block `i`.
    pub indexes: Vec<Vec<Vec<Row>>>,
}

impl DataFile {
    /// Reads the data file `name` (at most [`SIDE_FILE_LIMIT`](crate::input_text::SIDE_FILE_LIMIT)
    /// bytes; bytes that are not UTF-8 are taken as replacement characters, as old files have
    /// them) and splits it.
    ///
    /// # Errors
    /// [`Error::Io`] when it cannot be read, [`Error::Parse`] when it is over the limit.
    pub fn read(name: &str) -> Result<Self> {
        let path = std::path::Path::new(name);
        let bytes = crate::input_text::read_bytes(path, crate::input_text::SIDE_FILE_LIMIT)?;
        let text = String::from_utf8_lossy(crate::input_text::strip_bom(&bytes));
        Ok(Self::parse(name, text.lines().map(str::to_string)))
    }

    /// Splits `text` into index blocks and blocks.
    pub fn parse(source: &str, lines: impl Iterator<Item = String>) -> Self {
        let mut indexes: Vec<Vec<Vec<Row>>> = vec![vec![Vec::new()]];
        let mut blanks = 0;
        for (n, raw) in lines.enumerate() {
            let body = raw.split('#').next().unwrap_or("");
            let fields: Vec<String> = body.split_whitespace().map(str::to_string).collect();
            if fields.is_empty() {
                if raw.trim().is_empty() {
                    blanks += 1;
                }
                continue;
            }
            if blanks > 0 {
                let index = indexes.last_mut().expect("one index block at least");
                if index.last().is_some_and(|b| !b.is_empty()) {
                    if blanks >= 2 {
                        indexes.push(vec![Vec::new()]);
                    } else {
                        index.push(Vec::new());
                    }
                } else if blanks >= 2 && index.iter().any(|b| !b.is_empty()) {
                    indexes.push(vec![Vec::new()]);
                }
                blanks = 0;
            }
            let index = indexes.last_mut().expect("one index block at least");
            index.last_mut().expect("one block at least").push(Row {
                line: n + 1,
                fields,
            });
        }
        for index in &mut indexes {
            index.retain(|b| !b.is_empty());
        }
        indexes.retain(|i| !i.is_empty());
        Self {
            source: source.to_string(),
            indexes,
        }
    }
}

/// One `using` entry.
#[derive(Debug, Clone)]
pub enum Column {
    /// Column `n` (1-based; 0 is the point's number in its block).
    Field(usize),
    /// The block's number (gnuplot's column -1), the y of a one-column `splot`.
    Block,
    /// An expression in `$0`, `$1`, … (compiled with parameters `_0` … `_N`, N the largest
    /// column used) and the columns it uses.
    Expression(Compiled, Vec<usize>),
}

/// `every point_incr:block_incr:start_point:start_block:end_point:end_block`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Every {
    /// Take every n-th point.
    pub point_step: usize,
    /// Take every n-th block.
    pub block_step: usize,
    /// First point of a block.
    pub first_point: usize,
    /// First block.
    pub first_block: usize,
    /// Last point of a block.
    pub last_point: usize,
    /// Last block.
    pub last_block: usize,
}

impl Default for Every {
    fn default() -> Self {
        Self {
            point_step: 1,
            block_step: 1,
            first_point: 0,
            first_block: 0,
            last_point: usize::MAX,
            last_block: usize::MAX,
        }
    }
}

/// A value read for one point: `None` where the data is missing (the line breaks there).
pub type Values = Option<Vec<f64>>;

/// The rows `index` and `every` select, block by block, each with its point number in its
/// block.
fn selected_rows<'a>(
    file: &'a DataFile,
    index: Option<(usize, usize, usize)>,
    every: &Every,
) -> Vec<Vec<(usize, &'a Row)>> {
    let mut out = Vec::new();
    let (i0, i1, istep) = index.unwrap_or((0, usize::MAX, 1));
    for (k, blocks) in file.indexes.iter().enumerate() {
        if k < i0 || k > i1 || (k - i0) % istep.max(1) != 0 {
            continue;
        }
        for (b, rows) in blocks.iter().enumerate() {
            if b < every.first_block
                || b > every.last_block
                || (b - every.first_block) % every.block_step.max(1) != 0
            {
                continue;
            }
            let block = rows
                .iter()
                .enumerate()
                .filter(|(p, _)| {
                    *p >= every.first_point
                        && *p <= every.last_point
                        && (p - every.first_point) % every.point_step.max(1) == 0
                })
                .collect();
            out.push(block);
        }
    }
    out
}

/// The values of `columns` for every selected row, block by block.
///
/// # Errors
/// [`Error::Parse`] naming the file and line for a column the line does not have, or a field
/// that is not a number.
pub fn read_columns(
    file: &DataFile,
    index: Option<(usize, usize, usize)>,
    every: &Every,
    columns: &[Column],
) -> Result<Vec<Vec<Values>>> {
    selected_rows(file, index, every)
        .into_iter()
        .enumerate()
        .map(|(b, rows)| {
            rows.into_iter()
                .map(|(p, row)| row_values(file, row, (p, b), columns))
                .collect()
        })
        .collect()
}

/// `with labels`: for every selected row with all of `columns` defined, their values and the
/// label text — field `text_field`'s text as written (`using 1:2:3`, `stringcolumn(3)`), or,
/// for `None`, the last column's value printed with `%g`.
///
/// # Errors
/// As [`read_columns`], and for a label field the line does not have.
pub fn read_labels(
    file: &DataFile,
    index: Option<(usize, usize, usize)>,
    every: &Every,
    columns: &[Column],
    text_field: Option<usize>,
) -> Result<Vec<(Vec<f64>, String)>> {
    let mut out = Vec::new();
    for (b, rows) in selected_rows(file, index, every).into_iter().enumerate() {
        for (p, row) in rows {
            let Some(mut values) = row_values(file, row, (p, b), columns)? else {
                continue;
            };
            let text = match text_field {
                Some(0) => p.to_string(),
                Some(n) => match row.fields.get(n - 1) {
                    Some(t) => t.trim_matches('"').to_string(),
                    None => {
                        return Err(Error::parse(
                            Location::new(&file.source, row.line),
                            format!("label column {n}, but this line has {}", row.fields.len()),
                        ))
                    }
                },
                None => match values.pop() {
                    Some(v) => crate::expr::format_g(v, 6),
                    None => continue,
                },
            };
            out.push((values, text));
        }
    }
    Ok(out)
}

fn row_values(
    file: &DataFile,
    row: &Row,
    (number, block): (usize, usize),
    columns: &[Column],
) -> Result<Values> {
    let at = || Location::new(&file.source, row.line);
    let field = |n: usize| -> Result<Option<f64>> {
        if n == 0 {
            return Ok(Some(number as f64));
        }
        let Some(text) = row.fields.get(n - 1) else {
            return Err(Error::parse(
                at(),
                format!(
                    "using column {n}, but this line has {} column{}",
                    row.fields.len(),
                    if row.fields.len() == 1 { "" } else { "s" }
                ),
            ));
        };
        if text == "?" || text.eq_ignore_ascii_case("nan") || text == "-" {
            return Ok(None);
        }
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(Error::parse(
                at(),
                format!(
                    "column {n} is `{}`, not a number",
                    crate::input_text::quote(text)
                ),
            )),
        }
    };
    let mut values = Vec::with_capacity(columns.len());
    for c in columns {
        let v = match c {
            Column::Field(n) => field(*n)?,
            Column::Block => Some(block as f64),
            Column::Expression(f, used) => {
                let max = used.iter().copied().max().unwrap_or(0);
                let mut args = Vec::with_capacity(max + 1);
                let mut missing = false;
                for n in 0..=max {
                    // A column the expression does not use may be absent or text.
                    match if used.contains(&n) {
                        field(n)
                    } else {
                        Ok(Some(0.0))
                    } {
                        Ok(Some(v)) => args.push(v),
                        Ok(None) => {
                            missing = true;
                            args.push(f64::NAN);
                        }
                        Err(e) => return Err(e),
                    }
                }
                let v = f.eval(&args);
                (!missing && v.is_finite()).then_some(v)
            }
        };
        match v {
            Some(v) => values.push(v),
            None => return Ok(None),
        }
    }
    Ok(Some(values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Context;

    fn file(text: &str) -> DataFile {
        DataFile::parse("d.dat", text.lines().map(str::to_string))
    }

    #[test]
    fn blocks_and_index_blocks() {
        let f = file("# head\n1 2\n3 4\n\n5 6\n\n\n7 8 # c\n9 10\n");
        assert_eq!(f.indexes.len(), 2);
        assert_eq!(f.indexes[0].len(), 2);
        assert_eq!(f.indexes[1][0].len(), 2);
        assert_eq!(f.indexes[1][0][0].line, 8);
    }

    #[test]
    fn columns_expressions_every_and_errors() {
        let f = file("1 2\n2 ?\n3 9\n4 16\n");
        let ctx = Context::new();
        let e = ctx.compile("_2*2", &["_0", "_1", "_2"]).unwrap();
        let cols = [Column::Field(1), Column::Expression(e, vec![2])];
        let v = read_columns(&f, None, &Every::default(), &cols).unwrap();
        assert_eq!(
            v,
            vec![vec![
                Some(vec![1.0, 4.0]),
                None,
                Some(vec![3.0, 18.0]),
                Some(vec![4.0, 32.0])
            ]]
        );
        let every = Every {
            point_step: 2,
            ..Every::default()
        };
        let v = read_columns(&f, None, &every, &[Column::Field(0), Column::Field(1)]).unwrap();
        assert_eq!(v, vec![vec![Some(vec![0.0, 1.0]), Some(vec![2.0, 3.0])]]);
        let e = read_columns(&f, None, &Every::default(), &[Column::Field(9)]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "d.dat:1: using column 9, but this line has 2 columns"
        );
        let bad = file("1 x\n");
        let e = read_columns(&bad, None, &Every::default(), &[Column::Field(2)]).unwrap_err();
        assert!(e.to_string().contains("d.dat:1: column 2 is `x`"));
    }
}

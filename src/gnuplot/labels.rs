//! `with labels`: the text of the last `using` column at each point of a data item (2D:
//! `using X:Y:TEXT`; 3D: `using X:Y:Z:TEXT`), the text a field as written (`3`,
//! `(stringcolumn(3))`) or a value printed with `%g`.

use super::data::{read_labels, Column};
use super::plotting::{Item, Source};
use super::session::Session;
use super::words::Cursor;
use crate::error::{Error, Result};
use crate::geom::Point3;

impl Session {
    /// The points (`dims` coordinates, 2 or 3; z is 0 in 2D) and texts of a `with labels`
    /// item.
    pub(super) fn label_points(
        &mut self,
        c: &Cursor<'_>,
        item: &Item,
        dims: usize,
    ) -> Result<(Vec<Point3>, Vec<String>)> {
        let Source::Data {
            file,
            using,
            index,
            every,
            ..
        } = &item.source
        else {
            return Err(c
                .error_at(item.at, "with labels is for data files (using X:Y:TEXT)")
                .into());
        };
        let Some(mut cols) = using.clone().filter(|u| u.len() > dims) else {
            let want = if dims == 2 { "X:Y:TEXT" } else { "X:Y:Z:TEXT" };
            return Err(c
                .error_at(item.at, format!("with labels needs using {want}"))
                .into());
        };
        let text_field = match cols.last() {
            Some(Column::Field(n)) => {
                let n = *n;
                cols.pop();
                Some(n)
            }
            _ => None,
        };
        let rows = read_labels(file, *index, every, &cols, text_field)
            .map_err(|e| Error::from(c.error_at(item.at, e.to_string())))?;
        let (points, texts) = rows
            .into_iter()
            .map(|(v, text)| {
                let z = if dims == 3 { v[2] } else { 0.0 };
                (Point3::new(v[0], v[1], z), text)
            })
            .unzip();
        Ok((points, texts))
    }
}

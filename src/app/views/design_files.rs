//! The exports of the map and the trade-off: the batch files the CLI's `map` and `pareto`
//! write (`analysis::explore::batch_file`), of what the compute worker has computed so far
//! (a point not yet computed has an empty value, and the pareto column is over the computed
//! designs).

use crate::analysis::explore::batch_file::Body;
use crate::analysis::explore::{non_dominated, DesignSpace, GridJob, Manifest, MapSpec, Shard};
use crate::app::compute::grid_store::GridStore;

/// The map's file: manifest, header, a row per pixel and the end line.
pub(super) fn map_file(map: &MapSpec, grids: &mut GridStore) -> String {
    let mut file: Vec<u8> = Vec::new();
    let job = GridJob::Map(map.clone());
    grids.want(&job);
    let values = grids.get(&job).expect("wanted above");
    let written = Manifest::of_map(map, Shard::WHOLE)
        .write(&mut file)
        .and_then(|()| {
            let mut body = Body::new(&mut file, &map.csv_header())?;
            for ix in 0..map.x.count {
                for iy in 0..map.y.count {
                    let value = values
                        .point(ix * map.y.count + iy)
                        .and_then(|point| point[0]);
                    body.row(&map.csv_row(ix, iy, value))?;
                }
            }
            body.finish()
        });
    written.expect("writing to memory does not fail");
    String::from_utf8(file).expect("the rows are UTF-8")
}

/// The trade-off's file: manifest, header, a row per design with its pareto flag, and the
/// end line.
pub(super) fn designs_file(space: &DesignSpace, grids: &mut GridStore) -> String {
    let mut file: Vec<u8> = Vec::new();
    let job = GridJob::Designs(space.clone());
    grids.want(&job);
    let values = grids.get(&job).expect("wanted above");
    let points: Vec<Option<Vec<f64>>> = (0..space.count())
        .map(|i| {
            values
                .point(i)
                .and_then(|point| point.iter().copied().collect())
        })
        .collect();
    let front = non_dominated(&points);
    let written = Manifest::of_design_space(space, Shard::WHOLE)
        .write(&mut file)
        .and_then(|()| {
            let mut body = Body::new(&mut file, &space.csv_header())?;
            for (index, (point, on_front)) in points.iter().zip(front).enumerate() {
                body.row(&space.csv_row(index, point.as_deref(), on_front))?;
            }
            body.finish()
        });
    written.expect("writing to memory does not fail");
    String::from_utf8(file).expect("the rows are UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::explore::{Axis, Metric};
    use crate::{ParamId, Params};

    #[test]
    fn the_map_export_is_the_batch_file_the_cli_writes() {
        // The map view's default map, built here so that this file does not import the view.
        let x = Axis::new(vec![ParamId::SpeedKmh], 20.0, 150.0, 128, false).expect("speed");
        let y = Axis::new(vec![ParamId::Wavelength], 0.5, 20.0, 128, true).expect("wavelength");
        let base = Params::default().check_ranges().expect("the defaults");
        let map = MapSpec::new(x, y, Metric::ZcAmplitude, base).expect("the default map");
        let mut grids = GridStore::default();
        grids.want(&GridJob::Map(map.clone()));
        loop {
            let missing = grids.missing();
            if missing.is_empty() {
                break;
            }
            for (job, start, end) in missing {
                grids.insert(&job, start, &job.evaluate(start, end), 0.0);
            }
        }
        let csv = map_file(&map, &mut grids);
        let lines: Vec<&str> = csv.lines().collect();
        assert!(lines[0].starts_with("# fracride map "));
        assert_eq!(
            lines[3],
            format!("# shard 0/1: {0} of {0} rows", map.pixels())
        );
        assert_eq!(lines[4], map.csv_header());
        let rows = &lines[5..lines.len() - 1];
        assert_eq!(rows.len(), map.pixels());
        for (item, row) in rows.iter().enumerate() {
            let (ix, iy) = (item / map.y.count, item % map.y.count);
            assert_eq!(*row, map.csv_row(ix, iy, map.pixel(ix, iy).ok()));
        }
        // FNV-1a over the body, from its definition.
        let hash = lines[4..lines.len() - 1]
            .iter()
            .flat_map(|line| line.bytes().chain(std::iter::once(b'\n')))
            .fold(0xcbf2_9ce4_8422_2325_u64, |hash, byte| {
                (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
            });
        assert_eq!(
            lines[lines.len() - 1],
            format!("# end: {} rows, fnv1a64 {hash:016x}", map.pixels())
        );
    }
}

//! The order to visit the waypoints in: nearest neighbour from the start, then 2-opt, on path distances.
//!
//! The route is an open path (it does not return to the start). Distances between waypoints are the
//! mean of the two directions' path distances, so the 2-opt sees a symmetric matrix. The route ignores
//! the ship's inertia (the competition's winner used a physics-aware estimate with turning costs; we do not:
//! a 2-opt on length plus 60 or 150 px per radian of turning at each waypoint, on straight-line headings,
//! changed RHEA's times on the bundled maps by no more than the noise between seeds).

/// Unreachable legs cost this many pixels, so that the route still orders every waypoint.
pub const UNREACHABLE_LEG: f64 = 1e6;

/// A route: waypoint indices (map order) in the order to visit them.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    /// Waypoint indices, first to visit first.
    pub order: Vec<usize>,
    /// The route's length in pixels: start to the first waypoint, then leg by leg.
    pub length: f64,
}

/// Plans a route from `from_start[j]` (start to waypoint `j`) and `between[i][j]` (waypoint to waypoint).
pub fn plan(from_start: &[f64], between: &[Vec<f64>]) -> Route {
    let n = from_start.len();
    let mut order = Vec::with_capacity(n);
    let mut used = vec![false; n];
    let mut last: Option<usize> = None;
    for _ in 0..n {
        let cost = |j: usize| match last {
            None => from_start[j],
            Some(i) => between[i][j],
        };
        let next = (0..n).filter(|&j| !used[j]).min_by(|&a, &b| cost(a).total_cmp(&cost(b)));
        let Some(next) = next else { break };
        used[next] = true;
        order.push(next);
        last = Some(next);
    }
    two_opt(&mut order, from_start, between);
    let length = route_length(&order, from_start, between);
    Route { order, length }
}

/// The length of visiting `order` from the start.
pub fn route_length(order: &[usize], from_start: &[f64], between: &[Vec<f64>]) -> f64 {
    let Some(&first) = order.first() else { return 0.0 };
    from_start[first] + order.windows(2).map(|w| between[w[0]][w[1]]).sum::<f64>()
}

/// Reverses segments while that shortens the open path (first improvement, bounded passes).
fn two_opt(order: &mut [usize], from_start: &[f64], between: &[Vec<f64>]) {
    let n = order.len();
    // The cost of the edge into position i (from the start when i == 0).
    let into =
        |order: &[usize], i: usize, node: usize| if i == 0 { from_start[node] } else { between[order[i - 1]][node] };
    for _ in 0..100 {
        let mut improved = false;
        for i in 0..n {
            for j in i + 1..n {
                let before = into(order, i, order[i]) + if j + 1 < n { between[order[j]][order[j + 1]] } else { 0.0 };
                let after = into(order, i, order[j]) + if j + 1 < n { between[order[i]][order[j + 1]] } else { 0.0 };
                if after + 1e-9 < before {
                    order[i..=j].reverse();
                    improved = true;
                }
            }
        }
        if !improved {
            break;
        }
    }
}

//! The breakpoint axes of look-up tables (tire tables, engine map, torque converter): which interval
//! between nodes holds a value. One place for it, because it is the inner loop of every table model.

use std::cell::Cell;

/// Axes up to this many nodes are counted without branches; longer ones are searched.
const COUNTED_NODES: usize = 64;

/// How many of `nodes` (strictly increasing) are at or below `v`: the index `partition_point`
/// finds. Short axes count every node with a compare and an add, which vectorises and has no
/// mispredicted branch (a binary search over 10–40 nodes costs several); NaN counts none.
pub fn at_or_below(nodes: &[f64], v: f64) -> usize {
    if nodes.len() <= COUNTED_NODES {
        nodes.iter().map(|&node| usize::from(node <= v)).sum()
    } else {
        nodes.partition_point(|&node| node <= v)
    }
}

/// Index i of the interval [nodes[i], nodes[i+1]] that holds `v`: the last node at or below it,
/// clamped to the first and last interval (`nodes` strictly increasing, two or more).
pub fn interval(nodes: &[f64], v: f64) -> usize {
    at_or_below(nodes, v).saturating_sub(1).min(nodes.len() - 2)
}

/// [`interval`], tried first at `hint`, the interval found last (which it then holds): a value that
/// moved little since, as a state between RK4 stages, is placed by two comparisons. The interval is
/// [`interval`]'s for any hint.
pub fn interval_near(nodes: &[f64], v: f64, hint: &Cell<usize>) -> usize {
    let (i, last) = (hint.get(), nodes.len() - 2);
    let holds = i <= last && (i == 0 || nodes[i] <= v) && (i == last || v < nodes[i + 1]);
    if holds {
        return i;
    }
    let found = interval(nodes, v);
    hint.set(found);
    found
}

/// The spacing of `nodes` (two or more) if they are equally spaced to 1e-9 of it, as measured tables
/// often are: [`uniform_interval`] then finds an interval by one division.
pub fn uniform_step(nodes: &[f64]) -> Option<f64> {
    let step = (nodes[nodes.len() - 1] - nodes[0]) / (nodes.len() - 1) as f64;
    let uniform =
        nodes.iter().enumerate().all(|(i, &v)| (v - (nodes[0] + i as f64 * step)).abs() <= 1e-9 * step);
    uniform.then_some(step)
}

/// [`interval`] on nodes equally spaced by `step` ([`uniform_step`]): one division, then one node
/// either way where the division rounded across a node.
pub fn uniform_interval(nodes: &[f64], step: f64, v: f64) -> usize {
    let last = nodes.len() - 2;
    let i = (((v - nodes[0]) / step) as usize).min(last);
    if i < last && nodes[i + 1] <= v {
        i + 1
    } else if i > 0 && v < nodes[i] {
        i - 1
    } else {
        i
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The count is the binary search's answer, at every node, one ulp either side, between nodes,
    /// beyond both ends and for NaN, on short (counted) and long (searched) uneven axes.
    #[test]
    fn counting_finds_the_searched_index() {
        for len in [2, 3, 11, 41, COUNTED_NODES, COUNTED_NODES + 1, 200] {
            let nodes: Vec<f64> = (0..len).map(|k| -1.0 + 0.03 * k as f64 + 1e-3 * (k * k) as f64).collect();
            let mut probes: Vec<f64> = nodes.iter().flat_map(|&s| [s.next_down(), s, s.next_up()]).collect();
            probes.extend((0..500).map(|k| -2.0 + 0.1 * k as f64 + 3.7e-4));
            probes.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
            for v in probes {
                assert_eq!(
                    at_or_below(&nodes, v),
                    nodes.partition_point(|&node| node <= v),
                    "{len} nodes, {v:e}"
                );
            }
        }
    }

    /// From any hint, `interval_near` finds `interval`'s interval (and holds it as the next hint):
    /// at every node, one ulp either side, between nodes, beyond both ends and for NaN.
    #[test]
    fn a_hint_never_changes_the_interval() {
        for len in [2, 3, 11, 21] {
            let nodes: Vec<f64> = (0..len).map(|k| -1.0 + 0.03 * k as f64 + 1e-3 * (k * k) as f64).collect();
            let mut probes: Vec<f64> = nodes.iter().flat_map(|&s| [s.next_down(), s, s.next_up()]).collect();
            probes.extend((0..60).map(|k| -2.0 + 0.1 * k as f64 + 3.7e-4));
            probes.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
            for v in probes {
                for start in 0..len + 2 {
                    let hint = Cell::new(start);
                    let found = interval_near(&nodes, v, &hint);
                    assert_eq!(found, interval(&nodes, v), "{len} nodes, {v:e}, hint {start}");
                    assert_eq!(interval_near(&nodes, v, &hint), found);
                    assert_eq!(hint.get(), found);
                }
            }
        }
    }

    /// On equally spaced nodes the division finds the interval the search finds: at the nodes, one
    /// ulp either side of them, between them, beyond both ends and for NaN.
    #[test]
    fn division_finds_the_searched_interval_on_equal_spacing() {
        let nodes: Vec<f64> = (0..=40).map(|k| -1.0 + 0.05 * k as f64).collect();
        let step = uniform_step(&nodes).expect("equally spaced");
        assert!(uniform_step(&[0.0, 0.1, 0.3]).is_none());
        let mut probes: Vec<f64> = nodes.iter().flat_map(|&s| [s.next_down(), s, s.next_up()]).collect();
        probes.extend((0..2200).map(|k| -1.1 + 1e-3 * k as f64 + 3.7e-4));
        probes.push(f64::NAN);
        for v in probes {
            let searched = nodes.partition_point(|&node| node <= v).saturating_sub(1).min(nodes.len() - 2);
            assert_eq!(uniform_interval(&nodes, step, v), searched, "{v:e}");
        }
    }
}

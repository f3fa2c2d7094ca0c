//! Tournament selection.

use super::evaluation::Evaluation;
use super::random::GaRng;
use super::ranking::compare;

/// Draws `size` individuals uniformly with replacement and returns the index of the best
/// by the feasibility rules; on a tie the one drawn first wins.
pub(crate) fn tournament(evaluations: &[Evaluation], size: usize, rng: &mut GaRng) -> usize {
    let mut winner = rng.index(evaluations.len());
    for _ in 1..size {
        let challenger = rng.index(evaluations.len());
        if compare(&evaluations[challenger], &evaluations[winner]).is_lt() {
            winner = challenger;
        }
    }
    winner
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_tournaments_pick_the_best() {
        let evaluations: Vec<Evaluation> = [5.0, 1.0, 3.0, 4.0].map(Evaluation::feasible).to_vec();
        let mut rng = GaRng::new(7);
        assert!((0..20).all(|_| tournament(&evaluations, 64, &mut rng) == 1));
    }

    #[test]
    fn size_one_is_uniform_choice() {
        let evaluations = vec![Evaluation::feasible(0.0); 4];
        let mut rng = GaRng::new(7);
        let mut counts = [0; 4];
        for _ in 0..4000 {
            counts[tournament(&evaluations, 1, &mut rng)] += 1;
        }
        assert!(
            counts.iter().all(|&c| (850..1150).contains(&c)),
            "{counts:?}"
        );
    }
}

//! gnuplot's command words as the demo tests count pages by them.

/// Whether `word` is gnuplot's `plot`, `splot` or `replot` or one of the abbreviations gnuplot
/// accepts for them (`p`, `sp`, `rep`, …).
pub fn is_plot_word(word: &str) -> bool {
    let abbreviates = |full: &str, shortest: usize| {
        word.len() >= shortest && word.len() <= full.len() && full.starts_with(word)
    };
    abbreviates("plot", 1) || abbreviates("splot", 2) || abbreviates("replot", 3)
}

/// <reference types="vite/client" />
// The write-up's sections, typeset by the build (build/writeup.js) from writeup/*.md.
declare module 'virtual:writeup' {
  /**
   * One section: its id (the anchor), position, title as text, typeset HTML, and the names
   * of the figures it places (src/ui/page/slots.js), in order.
   */
  const sections: { id: string; number: number; title: string; html: string; figures: string[] }[];
  export default sections;
}

// The live figures' formulas, typeset by the build (build/tex-prerender.js): 'I:' or 'D:'
// (inline, display) and the TeX → KaTeX's HTML of it.
declare module 'virtual:prerendered-tex' {
  const formulas: Map<string, string>;
  export default formulas;
}

// The figures' data that depends on nothing the reader does, computed by the build
// (build/figure-data.js) from src/ui/page/facts/figureData.js.
declare module 'virtual:figure-data' {
  const data: import('./facts/figureData.js').FigureData;
  export default data;
}

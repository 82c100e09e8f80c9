/// <reference types="vite/client" />
// The write-up's sections, typeset by the build (build/writeup.js) from writeup/*.md.
declare module 'virtual:writeup' {
  /** One section: its id (the anchor), position, title as text, and typeset HTML. */
  const sections: { id: string; number: number; title: string; html: string }[];
  export default sections;
}
